/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.
\*---------------------------------------------------------------------------*/

// The start time's alpha must be a volume fraction: a cell outside [0, 1]
// by more than initialAlphaTolerance (system/controlDict, default 1e-2;
// MULES leaves departures of 1e-6 to 1e-3 at most) is a fatal error naming
// the field and the worst cell.  Run before anything repairs or moves
// alpha: the conservative repair would spread a gross error through the
// whole field, step after step.  A step whose repair leaves such a
// departure says so (sphBoundAlpha.H).
const scalar alphaTolerance =
    runTime.controlDict().getOrDefault<scalar>("initialAlphaTolerance", 1e-2);
{
    const dictionary& controls = runTime.controlDict();

    if (!(alphaTolerance >= 0 && alphaTolerance < 1))
    {
        FatalIOErrorInFunction(controls)
            << "Entry 'initialAlphaTolerance' must lie in [0, 1), found "
            << alphaTolerance << exit(FatalIOError);
    }

    const alphaBoundsCheck check(alpha1, alphaTolerance);

    if (check.nCells())
    {
        FatalErrorInFunction
            << "In " << alpha1.objectPath() << ", " << check << nl
            << "    A volume fraction lies in [0, 1]: correct the field"
            << " (or raise initialAlphaTolerance in "
            << controls.name() << ")" << exit(FatalError);
    }
}
