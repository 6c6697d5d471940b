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
    Foam::absorptionModel

Description
    Run-time selectable base class of the models that turn SPH particles
    back into VOF liquid (absorption), the inverse of seedingModel.

    The hybrid VOF/SPH report (section 3) eliminates smoothed particles
    "when they fall back into the liquid volume"; a model decides which
    particles do, returns the volume and (optionally) the momentum they
    give back to the grid, and removes them from the cloud.

    Contract of absorb(), as seeding's: the model decides and returns
    what goes back, and does not write the grid.  dVolume[celli] is the
    liquid volume given back to cell celli [m^3] and dMomentum[celli] the
    momentum [kg m/s], i.e. the change of the cell momentum rho*U*V; the
    coupling (sphCoupling) applies both in one place, alpha with
    alphaTransfer::add and U conservatively.  No cell is given more than
    its room (1 - alpha)V, so alpha never exceeds 1: volume that does not
    fit in the particle's cell goes to its face neighbours with room
    (deposit()); what still does not fit stays in the particle, which
    keeps that volume and stays in the cloud.  So
        sum(dVolume) + (particle volume after) = (particle volume before).
    Cells whose alpha is above 1 receive nothing; alpha below 0 is not
    corrected here.

    deposit() places the particles of one call all together, so that the
    result depends neither on the order of the particles nor on the
    decomposition: the face neighbours across processor boundaries take
    part as the others do, their rooms and shares exchanged through the
    processor patches (roomSpill, of the library volumeTransfer).

    Selected by the keyword absorptionModel in the subModels dictionary of
    constant/sphCloudProperties; coefficients in \<model\>Coeffs.  The
    base is OpenFOAM's subModelBase (baseName() absorptionModel,
    modelType() the model's name, coeffDict() its \<model\>Coeffs, empty
    when absent), with the cloud's properties dictionary
    (sphCloud::subModelProperties) given to New.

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
    autoPtr<absorptionModel> absorption = absorptionModel::New
    (
        cloud.subModels(),
        cloud.subModelProperties(),
        mesh
    );
    ...
    scalarField dVolume;
    vectorField dMomentum;
    const label nAbsorbed = absorption->absorb
    (
        cloud, alpha1, runTime.deltaTValue(), dVolume, dMomentum
    );
    alphaTransfer::add(alpha1, dVolume);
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
#include "subModelBase.H"
#include "runTimeSelectionTables.H"
#include "sphCloud.H"
#include "processorFaces.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class absorptionModel Declaration
\*---------------------------------------------------------------------------*/

class absorptionModel
:
    public subModelBase
{
protected:

    // Protected Data

        //- The mesh
        const fvMesh& mesh_;

        //- The mesh's processor faces (deposit's spill across them)
        const processorFaces procFaces_;


    // Protected Member Functions

        //- Room left in cell celli [m^3]: (1 - alpha0)*V - dVolume, >= 0
        scalar room
        (
            const label celli,
            const scalarField& alpha0,
            const scalarField& dVolume
        ) const;

        //- Place the volumes v [m^3] of particles in cells (momentum per
        //  volume m: rho*U) in the grid, all particles of the call
        //  together, so that neither their order nor the decomposition
        //  matters:
        //  -# each cell takes what its particles hold, up to its room,
        //     from its particles in the order of their keys (originId: the
        //     same in any decomposition), so at most one is left partly;
        //  -# what is left of a cell is offered to its face neighbours (on
        //     this processor or across a processor boundary) in proportion
        //     to their room, up to all of it (roomSpill); a neighbour
        //     asked for more than its room by several cells takes the same
        //     fraction of each offer; the cell's particles give what was
        //     taken, again in key order, with their momentum.
        //  alpha0 is the alpha at the start of the step (what counts as
        //  full), dVolume the volume already placed; the volume and its
        //  momentum are added to dVolume and dMomentum.  left is what did
        //  not fit of each particle (0: all of it was placed).
        //  Collective: every processor calls it, with or without
        //  particles.
        void deposit
        (
            const labelUList& cells,
            const labelUList& keys,
            const UList<scalar>& v,
            const UList<vector>& m,
            const scalarField& alpha0,
            scalarField& dVolume,
            vectorField& dMomentum,
            scalarField& left
        ) const;

        //- How full each cell counts for deposit(): alpha0, plus the
        //  solid fraction of the cloud's moving bodies (at most 1), so
        //  that no liquid is put inside a body
        tmp<scalarField> fullness
        (
            const sphCloud& cloud,
            const scalarField& alpha0
        ) const;

        //- Give the chosen particles back to the grid together: their
        //  volume (and, with returnMomentum, their momentum rho*v*U)
        //  placed by deposit() in cells whose fullness is given by full
        //  (alpha, plus the solid fraction of bodies) and added to dVolume
        //  and dMomentum, the particles that fitted whole removed from
        //  the cloud, the others left with what did not fit.  going holds
        //  the chosen particles, goingIndex their places in the cloud.
        //  Returns per chosen particle whether it was removed; nPartial
        //  and carriedVolume count the others.  Collective.
        boolList giveBack
        (
            sphCloud& cloud,
            const scalarField& full,
            const UList<sphParcel*>& going,
            const labelUList& goingIndex,
            const bool returnMomentum,
            scalarField& dVolume,
            vectorField& dMomentum,
            label& nPartial,
            scalar& carriedVolume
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
            (
                const dictionary& subModels,
                dictionary& properties,
                const fvMesh& mesh
            ),
            (subModels, properties, mesh)
        );


    // Constructors

        //- Construct from the model type, the subModels dictionary, the
        //  cloud's properties dictionary and the mesh
        absorptionModel
        (
            const word& modelType,
            const dictionary& subModels,
            dictionary& properties,
            const fvMesh& mesh
        );

        //- No copy construct
        absorptionModel(const absorptionModel&) = delete;

        //- No copy assignment
        void operator=(const absorptionModel&) = delete;


    //- Select from the keyword absorptionModel of the subModels
    //  dictionary; properties (the cloud's, sphCloud::subModelProperties)
    //  must outlive the model
    static autoPtr<absorptionModel> New
    (
        const dictionary& subModels,
        dictionary& properties,
        const fvMesh& mesh
    );


    //- Destructor
    virtual ~absorptionModel() = default;


    // Member Functions

        //- Absorb particles of the cloud over a grid time step deltaT
        //  (called once per step): updates the particles' state, sets the
        //  volume dVolume [m^3] and momentum dMomentum [kg m/s] they give
        //  back per cell (sized to the number of cells; alpha is not
        //  changed: the caller applies them), removes the absorbed
        //  particles.  Returns the number of particles removed on this
        //  processor.  Collective.
        virtual label absorb
        (
            sphCloud& cloud,
            const volScalarField& alpha,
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
