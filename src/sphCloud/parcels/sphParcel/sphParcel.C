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

#include "sphParcel.H"
#include "Cloud.H"
#include "wallPolyPatch.H"
#include "wedgePolyPatch.H"
#include "symmetryPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "transform.H"
#include "sphBodyInteractionModel.H"
#include "plicReconstruction.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTemplateTypeNameAndDebug(Cloud<sphParcel>, 0);
}


const Foam::scalar Foam::sphParcel::minSplitShare = 0.05;


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphParcel::trackingData::trackingData
(
    const Cloud<sphParcel>& cloud,
    const scalar restitution
)
:
    particle::trackingData(cloud),
    restitution_(restitution),
    endVelocity_(false),
    outflowVolume_(0),
    nOutflow_(0),
    bodies_(nullptr),
    wallImpulse_(nullptr),
    nBodyHits_(0),
    nBodyStuck_(0),
    nStalled_(0),
    jetSplit_(false)
{
    if (restitution_ < 0 || restitution_ > 1)
    {
        FatalErrorInFunction
            << "Coefficient of restitution " << restitution_
            << " of cloud " << cloud.name() << " is not in [0, 1]"
            << exit(FatalError);
    }
}


Foam::sphParcel::sphParcel
(
    const polyMesh& mesh,
    const vector& position,
    const label celli
)
:
    particle(mesh, position, celli),
    U_(Zero),
    volume_(0),
    rho_(0),
    age_(0),
    liquidTime_(0),
    originId_(-1),
    airborne_(0),
    UEnd_(Zero)
{}


Foam::sphParcel::sphParcel
(
    const polyMesh& mesh,
    const vector& position,
    const label celli,
    const vector& U,
    const scalar volume,
    const scalar rho,
    const label originId
)
:
    particle(mesh, position, celli),
    U_(U),
    volume_(volume),
    rho_(rho),
    age_(0),
    liquidTime_(0),
    originId_(originId),
    airborne_(0),
    UEnd_(U)
{}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::sphParcel::reflected
(
    const vector& U,
    const vector& n,
    const scalar Un,
    const scalar e
)
{
    vector Ur(U - (1 + e)*Un*n);

    // With e = 0 the normal part is round-off of either sign: none may
    // be left pointing into the wall
    const scalar Urn = Ur & n;
    if (Urn > 0)
    {
        Ur -= Urn*n;
    }

    return Ur;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::sphParcel::move
(
    Cloud<sphParcel>& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    td.switchProcessor = false;
    td.keepParticle = true;

    // Face hits in a row that move the particle by no more than this
    // fraction of its step.  A particle pressed against a wall with a
    // velocity into it of round-off size (after an inelastic bounce,
    // restitution 0) hits the wall again and again without moving; so
    // may one at a point where many faces meet, a few times.  After
    // maxStalls such hits it ends its step where it is.
    static const scalar stallFraction = 1e-9;
    static const label maxStalls = 100;
    label nStalls = 0;

    while (td.keepParticle && !td.switchProcessor && stepFraction() < 1)
    {
        const scalar f0 = stepFraction();
        const scalar f = 1 - f0;

        trackToAndHitFace(f*trackTime*U_, f, cloud, td);

        age_ += (stepFraction() - f0)*trackTime;

        if (stepFraction() - f0 > stallFraction)
        {
            nStalls = 0;
        }
        else if (++nStalls >= maxStalls && td.keepParticle)
        {
            age_ += (1 - stepFraction())*trackTime;
            stepFraction() = 1;
            td.addStalled();
        }
    }

    if (td.bodies() && td.keepParticle && !td.switchProcessor)
    {
        hitBodies(cloud, td);
    }

    if (td.endVelocity() && td.keepParticle && !td.switchProcessor)
    {
        U_ = UEnd_;
    }

    return td.keepParticle;
}


bool Foam::sphParcel::hitPatch(Cloud<sphParcel>&, trackingData& td)
{
    const polyPatch& pp = mesh().boundaryMesh()[patch()];

    const bool handledByParticle =
        pp.coupled()
     || isA<wallPolyPatch>(pp)
     || isA<wedgePolyPatch>(pp)
     || isA<symmetryPolyPatch>(pp)
     || isA<symmetryPlanePolyPatch>(pp);

    if (handledByParticle)
    {
        // Let Foam::particle dispatch to the hit*Patch functions
        return false;
    }

    // Open patch (inlet, outlet, atmosphere): the liquid leaves the domain.
    // An empty patch is only reached if the tracking leaves the plane of a
    // 2-D case; the volume is then counted here rather than lost silently.
    td.addOutflow(volume_);
    td.keepParticle = false;

    return true;
}


void Foam::sphParcel::hitProcessorPatch(Cloud<sphParcel>&, trackingData& td)
{
    td.switchProcessor = true;
}


bool Foam::sphParcel::splitOnWall(const vector& nw, trackingData& td)
{
    const scalar Un = U_ & nw;
    const vector Ut(U_ - Un*nw);
    const scalar speed = mag(U_);
    const scalar cosBeta = speed > VSMALL ? mag(Ut)/speed : 0;

    // The jet's shares along the plate: (1 + cos beta)/2 forwards, the
    // rest backwards, both at the jet's speed (momentum along the wall
    // kept, the normal momentum given to the wall).  Grazing impacts
    // (backward share below minSplitShare) and impacts without a direction
    // along the wall leave the tangential velocity alone, as restitution 0
    const scalar backward = 0.5*(1 - cosBeta);
    if (Un <= 0 || backward < minSplitShare || mag(Ut) < SMALL*speed)
    {
        return false;
    }
    const vector t(Ut/mag(Ut));

    // The end-of-step velocity turns along its own tangent, with the same
    // shares (the volume is split once).  The wall takes the normal
    // momentum of the velocity the particle keeps (UEnd in an SPH step)
    vector UEndForward(UEnd_);
    vector UEndBackward(UEnd_);
    scalar UKeptn = Un;
    if (td.endVelocity())
    {
        UKeptn = UEnd_ & nw;
        const vector UEndt(UEnd_ - max(UKeptn, scalar(0))*nw);
        const scalar UEndSpeed = mag(UEnd_);
        const vector tEnd
        (
            mag(UEndt) > SMALL*UEndSpeed ? UEndt/mag(UEndt) : t
        );
        UEndForward = UEndSpeed*tEnd;
        UEndBackward = -UEndSpeed*tEnd;
    }
    if (UKeptn > 0)
    {
        td.addWallImpulse
        (
            face() - mesh().nInternalFaces(),
            rho_*volume_*UKeptn
        );
    }

    sphParcel* back = new sphParcel(*this);
    back->volume_ = backward*volume_;
    back->U_ = -speed*t;
    back->UEnd_ = td.endVelocity() ? UEndBackward : back->U_;
    // A tag of its own, from its parent's, the time step and where it hit
    // (a parent may split at two walls in one step): deposit() orders by
    // the tags, in any decomposition
    back->originId_ = plicReconstruction::randomSeed
    (
        position(),
        1e-3*cbrt(volume_),
        plicReconstruction::randomSeed
        (
            originId_,
            mesh().time().timeIndex()
        )
    );
    td.addSplit(back);

    volume_ *= 1 - backward;
    U_ = speed*t;
    if (td.endVelocity())
    {
        UEnd_ = UEndForward;
    }

    return true;
}


void Foam::sphParcel::hitWallPatch(Cloud<sphParcel>&, trackingData& td)
{
    // Unit normal of the wall face, out of the domain
    const vector nw = normal();

    if (td.jetSplit() && splitOnWall(nw, td))
    {
        return;
    }

    // A jet does not bounce: impacts that do not split lose their normal
    // velocity
    const scalar e = td.jetSplit() ? 0 : td.restitution();
    const scalar Un = U_ & nw;

    // Only a particle moving into the wall is reflected; one already moving
    // away (e.g. after an earlier reflection in the same step) is left alone
    if (Un > 0)
    {
        U_ = reflected(U_, nw, Un, e);
    }

    // The end-of-step velocity meets the same wall.  The velocity the
    // particle keeps (UEnd in an SPH step) gives the wall its momentum
    scalar UKeptn = Un;
    if (td.endVelocity())
    {
        UKeptn = UEnd_ & nw;
        if (UKeptn > 0)
        {
            UEnd_ = reflected(UEnd_, nw, UKeptn, e);
        }
    }

    if (UKeptn > 0)
    {
        td.addWallImpulse
        (
            face() - mesh().nInternalFaces(),
            rho_*volume_*(1 + e)*UKeptn
        );
    }
}


void Foam::sphParcel::hitBodies(Cloud<sphParcel>& cloud, trackingData& td)
{
    sphBodyInteractionModel::contactInfo info;

    if (!td.bodies()->contact(position(), cell(), info))
    {
        return;
    }

    const vector& n = info.normal;
    const scalar e = td.bodies()->restitution();
    const vector UKept0(td.endVelocity() ? UEnd_ : U_);

    // The velocity relative to the surface: only an approach is reflected
    const scalar Un = (U_ - info.velocity) & n;
    if (Un < 0)
    {
        U_ -= (1 + e)*Un*n;
    }
    if (td.endVelocity())
    {
        const scalar UEndn = (UEnd_ - info.velocity) & n;
        if (UEndn < 0)
        {
            UEnd_ -= (1 + e)*UEndn*n;
        }
    }

    // What the particle's kept velocity lost, the body gets
    const vector J(rho_*volume_*(UKept0 - (td.endVelocity() ? UEnd_ : U_)));
    if (magSqr(J) > 0)
    {
        td.bodies()->addImpulse(info, J);
    }

    // Out to the surface through the mesh, with no change of the step
    // fraction: a wall on the way stops it (hitWallPatch), a processor
    // patch hands it over and the next processor finishes the move
    const vector d = info.target - position();
    const scalar f = track(d, 0);

    if (f > 0 && onBoundaryFace())
    {
        hitFace(f*d, cloud, td);
    }

    td.addBodyHit
    (
        td.keepParticle && !td.switchProcessor
     && td.bodies()->inside(position())
    );
}


void Foam::sphParcel::transformProperties(const tensor& T)
{
    particle::transformProperties(T);
    U_ = transform(T, U_);

    // The end-of-step velocity crosses the patch with the parcel
    UEnd_ = transform(T, UEnd_);
}


void Foam::sphParcel::transformProperties(const vector& separation)
{
    particle::transformProperties(separation);
}


// ************************************************************************* //
