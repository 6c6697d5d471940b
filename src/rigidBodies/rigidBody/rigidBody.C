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

#include "rigidBody.H"
#include "quaternion.H"
#include "boundBox.H"
#include "volFields.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(rigidBody, 0);
}

const Foam::Enum<Foam::rigidBody::motionMode>
Foam::rigidBody::motionModeNames
({
    { motionMode::twoWay, "twoWay" },
    { motionMode::prescribed, "prescribed" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::rigidBody::calcCellWidths()
{
    const Vector<label>& solD = mesh_.solutionD();
    const pointField& pts = mesh_.points();
    const labelListList& cellPts = mesh_.cellPoints();

    label nSolved = 0;
    emptyDir_ = -1;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (solD[d] > 0)
        {
            ++nSolved;
        }
        else
        {
            emptyDir_ = d;
        }
    }
    if (nSolved != 2)
    {
        emptyDir_ = -1;
    }

    cellWidth_.setSize(mesh_.nCells());
    forAll(cellWidth_, celli)
    {
        const boundBox bb(pts, cellPts[celli], false);
        const vector span(bb.span());
        scalar w = 0;
        label n = 0;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            if (solD[d] > 0)
            {
                w += span[d];
                ++n;
            }
        }
        cellWidth_[celli] = w/max(n, 1);
    }
}


void Foam::rigidBody::calcMassProperties()
{
    const scalarField c(chi(current_));
    const vectorField& C = mesh_.C().primitiveField();
    const scalarField& V = mesh_.V().field();

    scalar vol = 0;
    symmTensor J(Zero);
    forAll(c, celli)
    {
        if (c[celli] > 0)
        {
            const vector r(localPoint(C[celli], current_));
            const scalar w = c[celli]*V[celli];
            vol += w;
            J += w*(magSqr(r)*symmTensor::I - sqr(r));
        }
    }
    reduce(vol, sumOp<scalar>());
    reduce(J, sumOp<symmTensor>());

    if (vol <= VSMALL)
    {
        FatalIOErrorInFunction(dict_)
            << "The body (entry 'shape', centre " << current_.centre
            << ") covers no cell of the mesh" << nl
            << exit(FatalIOError);
    }

    volume_ = vol;
    mass_ = density_*vol;

    // The body axes are the principal axes of a sphere or a box; on a mesh
    // the off-diagonal sums are round-off-small and are dropped
    inertia_ = diagTensor(density_*J.xx(), density_*J.yy(), density_*J.zz());
    if (emptyDir_ >= 0)
    {
        // 2D: only the rotation about the empty axis is solved; keep the
        // other two moments positive for sixDoFRigidBodyMotion
        const scalar Jz = inertia_[emptyDir_];
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            inertia_[d] = max(inertia_[d], 0.5*Jz);
        }
    }
}


void Foam::rigidBody::createMotion(const dictionary& stateDict)
{
    const scalar mv = virtualMassCoeff_*rhoRef_*volume_;
    const diagTensor Jv(virtualMassCoeff_*rhoRef_/density_*inertia_);

    dictionary motionDict;
    motionDict.add("mass", mass_ + mv);
    motionDict.add("momentOfInertia", inertia_ + Jv);
    motionDict.add("centreOfMass", centre0_);
    motionDict.add("orientation", Q0_);
    motionDict.add("report", false);

    dictionary solverDict(dict_.subOrEmptyDict("solver"));
    if (!solverDict.found("type"))
    {
        solverDict.add("type", "symplectic");
    }
    motionDict.add("solver", solverDict);
    if (dict_.found("restraints"))
    {
        motionDict.add("restraints", dict_.subDict("restraints"));
    }
    if (dict_.found("constraints"))
    {
        motionDict.add("constraints", dict_.subDict("constraints"));
    }

    dictionary motionState;
    if (stateDict.found("motionState"))
    {
        motionState = stateDict.subDict("motionState");
    }
    else
    {
        const diagTensor J(inertia_ + Jv);
        motionState.add("centreOfRotation", current_.centre);
        motionState.add("orientation", current_.Q);
        motionState.add("velocity", current_.v);
        motionState.add
        (
            "angularMomentum",
            vector(J & (current_.Q.T() & current_.omega))
        );
    }

    motion_.reset(new sixDoFRigidBodyMotion(motionDict, motionState, time()));
}


Foam::rigidBody::kinematics Foam::rigidBody::prescribed(const scalar t) const
{
    kinematics k;
    const scalar dt = t - time0_;
    k.centre = centre0_ + v0_*dt;
    const scalar w = mag(omega0_);
    if (w > VSMALL)
    {
        k.Q = (quaternion(omega0_/w, w*dt).R() & Q0_);
    }
    else
    {
        k.Q = Q0_;
    }
    k.v = v0_;
    k.omega = omega0_;
    return k;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::rigidBody::rigidBody
(
    const fvMesh& mesh,
    const word& dictName,
    const dictionary& stateDict,
    const scalar smoothingWidth,
    const scalar rhoRef,
    const scalar virtualMassCoeff
)
:
    regIOobject
    (
        IOobject
        (
            "rigidBody",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            dictName,
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    shape_(),
    mode_(motionMode::twoWay),
    density_(0),
    smoothingWidth_(smoothingWidth),
    rhoRef_(rhoRef),
    virtualMassCoeff_(virtualMassCoeff),
    cellWidth_(),
    emptyDir_(-1),
    volume_(0),
    mass_(0),
    inertia_(Zero),
    time0_(mesh.time().startTime().value()),
    centre0_(Zero),
    Q0_(tensor::I),
    v0_(Zero),
    omega0_(Zero),
    current_(),
    trial_(),
    vPrev_(Zero),
    omegaPrev_(Zero),
    motion_(),
    impulse_(Zero),
    angularImpulse_(Zero),
    pendingImpulse_(Zero),
    pendingAngularImpulse_(Zero)
{
    checkEntries
    (
        dict_,
        {
            "shape", "density", "centre", "orientation", "velocity",
            "angularVelocity", "mode", "solver", "restraints", "constraints"
        },
        wordList(),
        {"shape", "solver", "restraints", "constraints"}
    );
    density_ = dict_.get<scalar>("density");
    centre0_ = dict_.get<point>("centre");
    Q0_ = dict_.getOrDefault<tensor>("orientation", tensor::I);
    v0_ = dict_.get<vector>("velocity");
    omega0_ = dict_.get<vector>("angularVelocity");

    if (!(density_ > 0))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'density' is " << density_
            << ": the body's density must be positive [kg/m^3]" << nl
            << exit(FatalIOError);
    }

    const word modeName(dict_.get<word>("mode"));
    if (!motionModeNames.found(modeName))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'mode' is '" << modeName << "': expected one of "
            << flatOutput(motionModeNames.sortedToc()) << nl
            << exit(FatalIOError);
    }
    mode_ = motionModeNames[modeName];

    if (!dict_.isDict("shape"))
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'shape' must be a dictionary with the shape's type"
            << " and size, e.g. shape { type sphere; radius 0.01; }" << nl
            << exit(FatalIOError);
    }
    shape_ = bodyShape::New(dict_.subDict("shape"));

    // A body far larger than the domain covers it all and moves nothing;
    // its volume and inertia would overflow
    const scalar domain = mesh_.bounds().mag();
    if (!(shape_->boundingRadius() < 1e3*domain))
    {
        FatalIOErrorInFunction(dict_.subDict("shape"))
            << "Entry 'shape': the body's bounding radius "
            << shape_->boundingRadius() << " m is over 1000 times the"
            << " domain's size " << domain << " m" << nl
            << exit(FatalIOError);
    }

    if (mag((Q0_ & Q0_.T()) - tensor::I) > 1e-6 || det(Q0_) < 0)
    {
        FatalIOErrorInFunction(dict_)
            << "Entry 'orientation' " << Q0_ << " is not a rotation tensor"
            << nl << exit(FatalIOError);
    }

    calcCellWidths();

    if (stateDict.found("centre"))
    {
        // Restart: the state written at the start time
        time0_ = stateDict.get<scalar>("time0");
        current_.centre = stateDict.get<point>("centre");
        current_.Q = stateDict.get<tensor>("orientation");
        current_.v = stateDict.get<vector>("velocity");
        current_.omega = stateDict.get<vector>("angularVelocity");
        vPrev_ = stateDict.get<vector>("previousVelocity");
        omegaPrev_ = stateDict.get<vector>("previousAngularVelocity");
        volume_ = stateDict.get<scalar>("volume");
        mass_ = stateDict.get<scalar>("mass");
        inertia_ = stateDict.get<diagTensor>("momentOfInertia");

        Info<< "    rigid body state read from "
            << mesh.time().timeName()/"uniform" << endl;
    }
    else
    {
        current_.centre = centre0_;
        current_.Q = Q0_;
        current_.v = v0_;
        current_.omega = omega0_;
        vPrev_ = v0_;
        omegaPrev_ = omega0_;
        calcMassProperties();
    }

    if (mode_ == motionMode::twoWay)
    {
        createMotion(stateDict);
    }
    trial_ = current_;

    Info<< "    rigid body: " << shape_->type() << ", mode " << modeName
        << ", density " << density_ << nl
        << "    volume " << volume_;
    if (emptyDir_ < 0)
    {
        Info<< " (exact shape " << shape_->volume() << ")";
    }
    Info<< ", mass " << mass_ << nl
        << "    moment of inertia " << inertia_ << nl
        << "    centre " << current_.centre << ", velocity " << current_.v
        << ", angular velocity " << current_.omega << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::rigidBody::arm(const point& x, const kinematics& k) const
{
    vector r(x - k.centre);
    if (emptyDir_ >= 0)
    {
        r[emptyDir_] = 0;
    }
    return r;
}


Foam::point Foam::rigidBody::localPoint
(
    const point& x,
    const kinematics& k
) const
{
    return (k.Q.T() & arm(x, k));
}


Foam::tmp<Foam::scalarField> Foam::rigidBody::chi(const kinematics& k) const
{
    const vectorField& C = mesh_.C().primitiveField();
    auto tchi = tmp<scalarField>::New(C.size(), Zero);
    scalarField& c = tchi.ref();

    const scalar R = shape_->boundingRadius();
    forAll(C, celli)
    {
        const scalar h = 0.5*smoothingWidth_*cellWidth_[celli];
        const vector r(arm(C[celli], k));
        if (magSqr(r) < sqr(R + h))
        {
            c[celli] = shape_->chi(k.Q.T() & r, h);
        }
    }

    return tchi;
}


Foam::vector Foam::rigidBody::velocity
(
    const point& x,
    const kinematics& k
) const
{
    return k.v + (k.omega ^ arm(x, k));
}


bool Foam::rigidBody::inside(const point& x, const kinematics& k) const
{
    return shape_->signedDistance(localPoint(x, k)) < 0;
}


Foam::rigidBody::surfaceInfo Foam::rigidBody::nearestSurface
(
    const point& x,
    const kinematics& k
) const
{
    const point p(localPoint(x, k));

    surfaceInfo info;
    info.distance = shape_->signedDistance(p);
    info.inside = info.distance < 0;

    // Back to global coordinates; in 2D the point keeps its own position
    // along the empty direction
    point s(k.centre + (k.Q & shape_->nearestSurfacePoint(p)));
    if (emptyDir_ >= 0)
    {
        s[emptyDir_] = x[emptyDir_];
    }
    info.surfacePoint = s;
    info.normal = (k.Q & shape_->outwardNormal(p));
    info.velocity = velocity(s, k);

    return info;
}


void Foam::rigidBody::solve
(
    const vector& fluidForce,
    const vector& fluidTorque,
    const vector& g,
    const scalar deltaT,
    const scalar deltaT0,
    const scalar time
)
{
    if (mode_ == motionMode::prescribed)
    {
        trial_ = prescribed(time);
        return;
    }

    // Virtual mass: the explicit half, from the last step's accelerations
    const scalar mv = virtualMassCoeff_*rhoRef_*volume_;
    const diagTensor Jv(virtualMassCoeff_*rhoRef_/density_*inertia_);
    const vector a((current_.v - vPrev_)/deltaT);
    const vector alpha((current_.omega - omegaPrev_)/deltaT);

    vector F(fluidForce + mass_*g + mv*a + impulse_/deltaT);
    vector tau
    (
        fluidTorque
      + (current_.Q & (Jv & (current_.Q.T() & alpha)))
      + angularImpulse_/deltaT
    );

    if (emptyDir_ >= 0)
    {
        // 2D: in-plane force, torque about the empty axis
        F[emptyDir_] = 0;
        const scalar tz = tau[emptyDir_];
        tau = Zero;
        tau[emptyDir_] = tz;
    }

    // Starts from the state of the last newTime(), so repeated calls in
    // one step give the same answer
    motion_->update(true, F, tau, deltaT, deltaT0);

    trial_.centre = motion_->centreOfRotation();
    trial_.Q = motion_->orientation();
    trial_.v = motion_->v();
    trial_.omega = motion_->omega();
}


void Foam::rigidBody::commit()
{
    vPrev_ = current_.v;
    omegaPrev_ = current_.omega;
    current_ = trial_;
    if (motion_.valid())
    {
        motion_->newTime();
    }

    impulse_ = pendingImpulse_;
    angularImpulse_ = pendingAngularImpulse_;
    pendingImpulse_ = Zero;
    pendingAngularImpulse_ = Zero;
}


void Foam::rigidBody::addImpulse(const vector& J, const vector& L)
{
    pendingImpulse_ += J;
    pendingAngularImpulse_ += L;
}


void Foam::rigidBody::restoreImpulse(const vector& J, const vector& L)
{
    impulse_ = J;
    angularImpulse_ = L;
}


void Foam::rigidBody::writeState(dictionary& dict) const
{
    dict.set("mode", motionModeNames[mode_]);
    dict.set("time0", time0_);
    dict.set("centre", trial_.centre);
    dict.set("orientation", trial_.Q);
    dict.set("velocity", trial_.v);
    dict.set("angularVelocity", trial_.omega);
    dict.set("previousVelocity", current_.v);
    dict.set("previousAngularVelocity", current_.omega);
    dict.set("volume", volume_);
    dict.set("mass", mass_);
    dict.set("momentOfInertia", inertia_);
    if (motion_.valid())
    {
        dictionary ms;
        motion_->state().write(ms);
        dict.set("motionState", ms);
    }
}


// ************************************************************************* //
