/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Class
    Foam::seedingModel

Description
    Run-time selectable base class of the models that turn VOF liquid into
    SPH particles (seeding).

    A model looks at the volume fraction and velocity fields and returns
    the new particles together with the liquid volume it took from each
    cell, so that the solver removes exactly that volume from alpha and the
    total liquid volume (grid plus particles) is conserved.  The model
    never takes more than alpha*V from a cell.

    Moving bodies (sphBodyInteractionModel, given by setBodies) are walls
    for seeding: no particles from cells whose centre a body covers, and
    none at points inside a body.

    Selected by the keyword seedingModel in the subModels dictionary of
    constant/sphCloudProperties; coefficients in \<model\>Coeffs.  The
    base is OpenFOAM's subModelBase (baseName() seedingModel, modelType()
    the model's name, coeffDict() its \<model\>Coeffs, empty when absent
    unless the model requires them), with the cloud's properties
    dictionary (sphCloud::subModelProperties) given to New.

Usage
    \verbatim
    subModels
    {
        seedingModel    underResolvedCell;   // or none
        underResolvedCellCoeffs { gamma 0.5; particleVolume 1e-9; }
    }
    \endverbatim

SourceFiles
    seedingModel.C
    seedingModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef seedingModel_H
#define seedingModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "subModelBase.H"
#include "runTimeSelectionTables.H"
#include "IDLList.H"
#include "sphParcel.H"
#include "sphBodyInteractionModel.H"
#include "interpolationCellPoint.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class seedingModel Declaration
\*---------------------------------------------------------------------------*/

class seedingModel
:
    public subModelBase
{
protected:

    // Protected Data

        //- The mesh
        const fvMesh& mesh_;

        //- The moving bodies (nullptr: none)
        const sphBodyInteractionModel* bodies_;

        //- Span of each cell's bounding box (made on first use)
        mutable autoPtr<vectorField> cellSpans_;


    // Protected Member Functions

        //- Span of each cell's bounding box: the dx_i of eq. 1 of the
        //  report (made on first use; the mesh does not move)
        const vectorField& cellSpans() const;

        //- The outward interface normal of a candidate cell (Youngs), or
        //  zero if the cell must not seed: no normal, a body covers its
        //  centre, or (outwardOnly) its liquid does not move outward
        vector seedNormal
        (
            const label celli,
            const vector& gradAlpha,
            const vector& U,
            const bool outwardOnly
        ) const;

        //- Seed n particles of volume vp below the PLIC plane (outward
        //  normal nOut) of cell celli, at random but reproducibly (the
        //  seed from the cell centre and the time index), each with the
        //  velocity interpolated at its position and density rho; points
        //  inside a body are dropped (their liquid stays).  Appends the
        //  particles and returns the volume they carry; nMade counts them.
        scalar seedCell
        (
            const label celli,
            const vector& nOut,
            const scalar alpha,
            const label n,
            const scalar vp,
            const scalar rho,
            const interpolationCellPoint<vector>& UInterp,
            const scalar quantum,
            IDLList<sphParcel>& particles,
            label& nMade
        ) const;


public:

    //- Runtime type information
    TypeName("seedingModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            seedingModel,
            dictionary,
            (
                const dictionary& subModels,
                dictionary& properties,
                const fvMesh& mesh
            ),
            (subModels, properties, mesh)
        );


    // Constructors

        //- Construct from the model type, the subModels dictionary, the
        //  cloud's properties dictionary and the mesh; coeffsRequired: a
        //  missing \<modelType\>Coeffs is an error (else it reads empty)
        seedingModel
        (
            const word& modelType,
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh,
            const bool coeffsRequired = false
        );

        //- No copy construct
        seedingModel(const seedingModel&) = delete;

        //- No copy assignment
        void operator=(const seedingModel&) = delete;


    //- Select from the keyword seedingModel of the subModels dictionary;
    //  properties (the cloud's, sphCloud::subModelProperties) must
    //  outlive the model
    static autoPtr<seedingModel> New
    (
        const dictionary& subModels,
        dictionary& properties,
        const fvMesh& mesh
    );


    //- Destructor
    virtual ~seedingModel() = default;


    // Static Member Functions

        //- Warn when gamma >= maxCo or maxAlphaCo of system/controlDict
        //  (|u| dt/dx is the cell Courant number, so a threshold at or
        //  above the Courant limit can never be met).  Returns true if a
        //  warning was given.
        static bool checkCourantLimits
        (
            const scalar gamma,
            const Time& runTime
        );


        //- The mean cell size over the mesh [m]: (V/D)^(1/d) averaged,
        //  d the number of solved directions and D the mesh's extent in
        //  the others (1 in 3D)
        static scalar meanCellSize(const fvMesh& mesh);


    // Member Functions

        //- The nominal spacing of the particles the model makes [m], for
        //  a smoothing length given relative to it (sphDynamics
        //  hOverSpacing); negative if the model cannot tell
        virtual scalar nominalSpacing() const
        {
            return -1;
        }

        //- Treat the bodies of the model as walls (ignored if the model
        //  has no bodies)
        void setBodies(const sphBodyInteractionModel& bodies)
        {
            bodies_ = (bodies.active() ? &bodies : nullptr);
        }

        //- Seed from alpha and U over the current time step: append the new
        //  particles (density rho) and set dV[celli] to the liquid volume
        //  taken from each cell (the sum of its particles' volumes).
        //  Returns the number of particles made on this processor.
        virtual label seed
        (
            const volScalarField& alpha,
            const volVectorField& U,
            const scalar rho,
            IDLList<sphParcel>& particles,
            scalarField& dV
        ) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
