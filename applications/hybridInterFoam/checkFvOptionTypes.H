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

// Before createFields.H builds the fvOptions: each option's 'type' must be
// one word.  fv::option::New would otherwise abort with a stack trace on a
// sub-dictionary or a list there; this is a fatal error naming the file.
{
    const fileNameList dirs({runTime.system(), runTime.constant()});
    for (const fileName& dir : dirs)
    {
        IOobject io
        (
            "fvOptions",
            dir,
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        );
        if (!io.typeHeaderOk<IOdictionary>(true))
        {
            continue;
        }
        const IOdictionary options(io);
        for (const entry& e : options)
        {
            if (!e.isDict())
            {
                continue;
            }
            const entry* typePtr =
                e.dict().findEntry("type", keyType::LITERAL);
            if
            (
                typePtr
             && !(
                    typePtr->isStream()
                 && typePtr->stream().size() == 1
                 && typePtr->stream()[0].isWord()
                 )
            )
            {
                FatalIOErrorInFunction(e.dict())
                    << "Entry 'type' of the option '" << e.keyword()
                    << "' must be the option's type name, one word" << nl
                    << exit(FatalIOError);
            }
        }
    }
}
