/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | hybridInterFoam: VOF grid + SPH particles
   \\    /   O peration     |
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam, built on OpenFOAM v1912.

    OpenFOAM is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

Class
    Foam::absorptionModel

Description
    Run-time selectable base class of the models that turn SPH particles
    back into VOF liquid (absorption), the inverse of seedingModel.

    The hybrid VOF/SPH report (section 3) eliminates smoothed particles
    "when they fall back into the liquid volume"; a model decides which
    particles do, returns their volume to alpha and (optionally) their
    momentum to the grid, and removes them from the cloud.

    Conservation contract of absorb(): alpha is updated in place so that
    sum(alpha*V) grows by exactly the volume given back (to round-off),
    dVolume[celli] is the volume added to cell celli [m^3] and
    dMomentum[celli] the momentum added to it [kg m/s], i.e. the change of
    the cell momentum rho*U*V that the solver applies to U.  Alpha never
    exceeds 1: volume that does not fit in the particle's cell goes to its
    face neighbours with room (deposit()); what still does not fit stays in
    the particle, which keeps that volume and stays in the cloud.  So
        sum(dVolume) + (particle volume after) = (particle volume before).
    Cells whose alpha is above 1 on entry receive nothing and are not
    changed; alpha below 0 is not corrected here.

    Spilling uses the local face neighbours only (mesh.cellCells()), so no
    volume crosses a processor boundary: in parallel a particle next to a
    full processor-boundary cell may keep part of its volume a step longer.

    Selected by the keyword absorptionModel in the subModels dictionary of
    constant/sphCloudProperties; coefficients in \<model\>Coeffs.

Usage
    \verbatim
    subModels
    {
        absorptionModel alphaThreshold;     // or none
        alphaThresholdCoeffs { alphaAbsorb 0.5; maxLiquidTime 0.05; }
    }
    \endverbatim

    Solver side, once per grid time step after the particles moved:
    \verbatim
    autoPtr<absorptionModel> absorption =
        absorptionModel::New(cloud.subModels(), mesh);
    ...
    scalarField dVolume;
    vectorField dMomentum;
    const label nAbsorbed = absorption->absorb
    (
        cloud, alpha1, runTime.deltaTValue(), dVolume, dMomentum
    );
    \endverbatim

SourceFiles
    absorptionModel.C
    absorptionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef absorptionModel_H
#define absorptionModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "sphCloud.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class absorptionModel Declaration
\*---------------------------------------------------------------------------*/

class absorptionModel
{
protected:

    // Protected Data

        //- The mesh
        const fvMesh& mesh_;

        //- The model's coefficients (\<type\>Coeffs, empty if absent)
        const dictionary coeffs_;


    // Protected Member Functions

        //- Room left in cell celli [m^3]: (1 - alpha0)*V - dVolume, >= 0
        scalar room
        (
            const label celli,
            const scalarField& alpha0,
            const scalarField& dVolume
        ) const;

        //- Place up to v [m^3] in cell celli and, what does not fit, in
        //  its face neighbours with room: first in proportion to their
        //  room (one pass, in the order of mesh.cellCells()), then a
        //  second pass in the same order filling each in turn (takes up
        //  the round-off of the first).  alpha0 is the alpha at the start
        //  of the step, dVolume the volume already placed; both the
        //  volume and m*volume (m: momentum per volume, rho*U) are added
        //  to dVolume and dMomentum.  Returns the volume that did not fit
        //  (0 when all of v was placed).
        scalar deposit
        (
            const label celli,
            const scalar v,
            const vector& m,
            const scalarField& alpha0,
            scalarField& dVolume,
            vectorField& dMomentum
        ) const;

        //- Set alpha = min(alpha0 + dVolume/V, 1) in the cells that
        //  received volume and correct the boundary conditions
        void applyVolume
        (
            volScalarField& alpha,
            const scalarField& alpha0,
            const scalarField& dVolume
        ) const;


public:

    //- Runtime type information
    TypeName("absorptionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            absorptionModel,
            dictionary,
            (const dictionary& subModels, const fvMesh& mesh),
            (subModels, mesh)
        );


    // Constructors

        //- Construct from the subModels dictionary, the model type and mesh
        absorptionModel
        (
            const word& modelType,
            const dictionary& subModels,
            const fvMesh& mesh
        );

        //- No copy construct
        absorptionModel(const absorptionModel&) = delete;

        //- No copy assignment
        void operator=(const absorptionModel&) = delete;


    //- Select from the keyword absorptionModel of the subModels dictionary
    static autoPtr<absorptionModel> New
    (
        const dictionary& subModels,
        const fvMesh& mesh
    );


    //- Destructor
    virtual ~absorptionModel() = default;


    // Member Functions

        //- The coefficients dictionary
        const dictionary& coeffs() const
        {
            return coeffs_;
        }

        //- Absorb particles of the cloud into alpha over a grid time step
        //  deltaT (called once per step): updates the particles' state,
        //  returns volume (and momentum) to the grid, updates alpha in
        //  place, sets dVolume [m^3] and dMomentum [kg m/s] per cell
        //  (sized to the number of cells), removes the absorbed particles.
        //  Returns the number of particles removed on this processor.
        virtual label absorb
        (
            sphCloud& cloud,
            volScalarField& alpha,
            const scalar deltaT,
            scalarField& dVolume,
            vectorField& dMomentum
        ) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
