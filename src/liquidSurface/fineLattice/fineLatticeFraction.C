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

#include "fineLattice.H"
#include "volPointInterpolation.H"
#include "calculatedFvPatchFields.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace Foam
{
    //- Volume fractions this close to 0 or 1 count as pure
    static const scalar pureTol = 1e-8;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField> Foam::fineLattice::totalFraction
(
    const volScalarField& alpha,
    const scalarField& fp,
    const scalarField& ft,
    scalarField& targetLiquid
) const
{
    const scalarField& V = mesh_.V();
    const scalar r3 = scalar(r_*r_*r_);

    // Liquid volume of each refined cell: grid plus splatted particles
    scalarField liquid(cells_.size());
    // and the same with the particles' tent splat, the matching's target
    targetLiquid.setSize(cells_.size());
    // (calculated patches: the case's boundary conditions, e.g. inletOutlet
    // needing phi, are not evaluated; values are set below; processor
    // patches stay coupled)
    wordList alphaTotalTypes
    (
        alpha.boundaryField().size(),
        calculatedFvPatchScalarField::typeName
    );
    forAll(alphaTotalTypes, patchi)
    {
        if (alpha.boundaryField()[patchi].coupled())
        {
            alphaTotalTypes[patchi] = alpha.boundaryField()[patchi].type();
        }
    }
    tmp<volScalarField> tAlphaTotal
    (
        new volScalarField
        (
            IOobject
            (
                "alphaTotal",
                alpha.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_,
            dimensionedScalar(dimless, Zero),
            alphaTotalTypes
        )
    );
    volScalarField& alphaTotal = tAlphaTotal.ref();
    alphaTotal.primitiveFieldRef() = alpha.primitiveField();
    forAll(cells_, ci)
    {
        scalar particleV = 0;
        scalar tentV = 0;
        for (label k = 0; k < r_; ++k)
        {
            for (label j = 0; j < r_; ++j)
            {
                for (label i = 0; i < r_; ++i)
                {
                    for (label m = 0; m < 8; ++m)
                    {
                        const label n =
                            node(ci, i + hexA[m], j + hexB[m], k + hexC[m]);
                        particleV += fp[n];
                        tentV += ft[n];
                    }
                }
            }
        }
        const label celli = cells_[ci];
        liquid[ci] =
            min(alpha[celli]*V[celli] + particleV*V[celli]/r3/8.0, V[celli]);
        alphaTotal[celli] = liquid[ci]/V[celli];
        targetLiquid[ci] =
            min(alpha[celli]*V[celli] + tentV*V[celli]/r3/8.0, V[celli]);
    }
    forAll(nonHexActive_, i)
    {
        const label celli = nonHexActive_[i];
        const scalar pv = polyLiquid_.size() ? polyLiquid_[i] : 0;
        alphaTotal[celli] = min(alpha[celli] + pv/V[celli], 1);
    }
    // Boundary values: alpha's, plus the particle liquid of the next cell
    forAll(alphaTotal.boundaryField(), patchi)
    {
        fvPatchScalarField& pt = alphaTotal.boundaryFieldRef()[patchi];
        const fvPatchScalarField& pa = alpha.boundaryField()[patchi];
        if (pt.coupled())
        {
            continue;
        }
        const labelUList& faceCells = pt.patch().faceCells();
        forAll(pt, facei)
        {
            const label celli = faceCells[facei];
            pt[facei] = min
            (
                pa[facei] + alphaTotal[celli] - alpha[celli],
                1
            );
        }
    }

    alphaTotal.correctBoundaryConditions();

    return tAlphaTotal;
}


Foam::tmp<Foam::scalarField> Foam::fineLattice::combine
(
    const volScalarField& alpha,
    const volScalarField& alphaTotal,
    const scalarField& fp
) const
{
    const label nNodes = points_.size();
    const label nPoints = mesh_.nPoints();

    // The particles predominate: their own fraction is kept and the grid
    // interpolant of all the liquid (grid plus particles, so the two meet
    // without a gap) fills in wherever it is higher
    tmp<scalarField> tf(new scalarField());
    scalarField& f = tf.ref();
    const tmp<scalarField> tPgrid(pointValues(alpha));
    const scalarField& Pgrid = tPgrid();

    // Presence of grid liquid around each point; the coarse field
    // counts in full at the points of non-hex cells
    scalarField share(nPoints, Zero);
    forAll(share, pointi)
    {
        if (Pgrid[pointi] > pureTol)
        {
            share[pointi] = 1;
        }
    }
    scalarField cellShare(pos(alpha.primitiveField() - pureTol));
    for (const label celli : nonHexActive_)
    {
        cellShare[celli] = 1;
        for (const label pointi : mesh_.cellPoints()[celli])
        {
            share[pointi] = 1;
        }
    }
    syncTools::syncPointList(mesh_, share, maxEqOp<scalar>(), 0.0);

    // (no particles anywhere: all the liquid is the grid's, whose
    // interpolant step 1 made)
    scalarField gTotal;
    if
    (
        returnReduce
        (
            parts_.empty() && gridFraction_.size() == nNodes,
            andOp<bool>()
        )
    )
    {
        gTotal = gridFraction_;
    }
    else
    {
        pointsToNodes
        (
            volPointInterpolation::New(mesh_).interpolate(alphaTotal)()
           .primitiveField(),
            gTotal
        );
        setCentres(alphaTotal.primitiveField(), gTotal);
    }
    scalarField gShare;
    pointsToNodes(share, gShare);
    setCentres(cellShare, gShare);
    f.setSize(nNodes);
    forAll(f, n)
    {
        f[n] = min(fp[n] + gShare[n]*max(gTotal[n] - fp[n], 0), 1);
    }

    return tf;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::fineLattice::fraction
(
    const volScalarField& alpha,
    const bool matchVolume
) const
{
    const label nNodes = points_.size();
    const scalarField fp
    (
        particleFraction_.size() ? particleFraction_ : scalarField(nNodes, 0)
    );
    const scalarField ft
    (
        tentFraction_.size() ? tentFraction_ : scalarField(nNodes, 0)
    );

    const labelList refined(refinedIndex());
    scalarField targetLiquid;
    const tmp<volScalarField> tAlphaTotal
    (
        totalFraction(alpha, fp, ft, targetLiquid)
    );
    tmp<scalarField> tf(combine(alpha, tAlphaTotal(), fp));

    if (!matchVolume || returnReduce(cells_.empty(), andOp<bool>()))
    {
        return tf;
    }

    matchVolumes(refined, targetLiquid, tf.ref());
    return tf;
}


// ************************************************************************* //
