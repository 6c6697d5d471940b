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

#include "rigidBodyPenalisation.H"
#include "fvMatrices.H"
#include "fvmSup.H"
#include "fvcGrad.H"
#include "mathematicalConstants.H"
#include "gravityMeshObject.H"
#include "zeroGradientFvPatchFields.H"
#include "quaternion.H"
#include "addToRunTimeSelectionTable.H"
#include "entryCheck.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(rigidBodyPenalisation, 0);
    addToRunTimeSelectionTable(option, rigidBodyPenalisation, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::vector Foam::fv::rigidBodyPenalisation::gravity() const
{
    // interFoam's g (readGravitationalAcceleration.H): the mesh object of
    // the time registry, read from constant/g
    return meshObjects::gravity::New(mesh_.time()).value();
}


Foam::scalar Foam::fv::rigidBodyPenalisation::holdCoeff
(
    const scalar chi
) const
{
    if (!fractionHold_)
    {
        return penalty_*chi;
    }

    // kappa/(1 + kappa) = chi below the cap: a cell holds the share chi of
    // the velocity the fluid would have without the body
    if (chi < penalty_/(1 + penalty_))
    {
        return chi/(1 - chi);
    }
    return penalty_;
}


Foam::vector Foam::fv::rigidBodyPenalisation::surfaceTorque
(
    const volScalarField& rho,
    const volVectorField& U
) const
{
    const volScalarField& p = mesh_.lookupObject<volScalarField>(pName_);
    const volScalarField& nu = mesh_.lookupObject<volScalarField>(nuName_);
    const vectorField& C = mesh_.C().primitiveField();
    const scalarField& V = mesh_.V().field();
    const rigidBody::kinematics& k = body_->current();
    const bodyShape& shape = body_->shape();
    const scalar R = shape.boundingRadius();

    const volVectorField gradChi(fvc::grad(chi_));
    const volTensorField gradU(fvc::grad(U));

    vector T(Zero);
    forAll(C, celli)
    {
        const vector r(body_->arm(C[celli], k));
        const scalar h = body_->smoothingHalfWidth(celli);
        if (magSqr(r) > sqr(R + 6*h))
        {
            continue;
        }
        const point x(k.Q.T() & r);
        const vector n(k.Q & shape.outwardNormal(x));

        // Pressure on the smoothed surface: -grad(chi) dV is its area
        // element, along the shape's own normal, so that the pressure has
        // no torque on a sphere whatever the grid
        const vector& gc = gradChi[celli];
        if (magSqr(gc) > 0)
        {
            const vector dA(-(n & gc)*V[celli]*n);
            T -= p[celli]*(r ^ dA);
        }

        // Viscous stress on a shell in the free fluid just outside the
        // smoothing band (the cells with chi > 0 move with the body and
        // carry no shear): signed distances 2h to 6h, the area element the
        // derivative of a fraction smoothed like chi over 2h about 4h
        const scalar s = (shape.signedDistance(x) - 4*h)/(2*h);
        if (mag(s) < 1)
        {
            const scalar w =
                0.25/h*(1 + Foam::cos(constant::mathematical::pi*s));
            const vector dA(w*V[celli]*n);
            const tensor& gU = gradU[celli];
            const tensor tau(rho[celli]*nu[celli]*(gU + gU.T()));
            T += (r ^ (tau & dA));
        }
    }
    reduce(T, sumOp<vector>());

    return T;
}


void Foam::fv::rigidBodyPenalisation::insideMomentum
(
    const volScalarField& rho,
    const volVectorField& U,
    vector& P,
    vector& L
) const
{
    const vectorField& C = mesh_.C().primitiveField();
    const scalarField& V = mesh_.V().field();
    const scalarField& chi = chi_.primitiveField();
    const rigidBody::kinematics& k = body_->current();

    P = Zero;
    L = Zero;
    forAll(chi, celli)
    {
        if (chi[celli] > 0)
        {
            const vector m(chi[celli]*rho[celli]*V[celli]*U[celli]);
            P += m;
            L += (body_->arm(C[celli], k) ^ m);
        }
    }
    reduce(P, sumOp<vector>());
    reduce(L, sumOp<vector>());
}


void Foam::fv::rigidBodyPenalisation::checkStep()
{
    const label timeIndex = mesh_.time().timeIndex();
    if (timeIndex == stepIndex_)
    {
        return;
    }

    if (pending_)
    {
        commit();
    }

    chi_.primitiveFieldRef() = body_->chi();
    chi_.correctBoundaryConditions();
    stepIndex_ = timeIndex;
}


void Foam::fv::rigidBodyPenalisation::commit()
{
    body_->commit();
    Pin0_ = Pin_;
    Lin0_ = Lin_;
    pending_ = false;

    if (!writeToFile())
    {
        return;
    }

    const rigidBody::kinematics& k = body_->current();
    const quaternion q(k.Q);

    OFstream& os = file();
    os  << trialTime_
        << tab << k.centre.x() << tab << k.centre.y() << tab << k.centre.z()
        << tab << k.v.x() << tab << k.v.y() << tab << k.v.z()
        << tab << q.w() << tab << q.v().x() << tab << q.v().y()
        << tab << q.v().z()
        << tab << k.omega.x() << tab << k.omega.y() << tab << k.omega.z()
        << tab << force_.x() << tab << force_.y() << tab << force_.z()
        << tab << torque_.x() << tab << torque_.y() << tab << torque_.z()
        << tab << particleForce_.x() << tab << particleForce_.y()
        << tab << particleForce_.z()
        << tab << particleTorque_.x() << tab << particleTorque_.y()
        << tab << particleTorque_.z()
        << endl;
}


void Foam::fv::rigidBodyPenalisation::writeState() const
{
    IOdictionary state
    (
        IOobject
        (
            "rigidBodyState",
            mesh_.time().timeName(),
            "uniform",
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    body_->writeState(state);
    state.set("time", trialTime_);
    state.set("insideMomentum", Pin_);
    state.set("insideAngularMomentum", Lin_);
    state.set("force", force_);
    state.set("torque", torque_);
    state.set("particleForce", particleForce_);
    state.set("particleTorque", particleTorque_);

    // Full precision whatever writePrecision says: a restart continues
    // the body from these numbers
    const unsigned int oldPrecision = IOstream::defaultPrecision(17);
    state.regIOobject::write();
    IOstream::defaultPrecision(oldPrecision);

    // chi of the state at the end of the step, for ParaView
    volScalarField chiEnd
    (
        IOobject
        (
            "chi",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    chiEnd.primitiveFieldRef() = body_->chi(body_->trial());
    chiEnd.correctBoundaryConditions();
    chiEnd.write();
}


void Foam::fv::rigidBodyPenalisation::writeFileHeader()
{
    if (!writeToFile())
    {
        return;
    }

    OFstream& os = file();
    functionObjects::writeFile::writeHeader
    (
        os,
        "Rigid body " + name_ + " (force and torque: fluid on"
        " body, without the body's weight; FP, TP: the particles' impacts)"
    );
    writeHeaderValue(os, "mass", body_->mass());
    writeHeaderValue(os, "volume", body_->volume());
    writeCommented(os, "time");
    const wordList cols
    ({
        "x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz",
        "omegax", "omegay", "omegaz", "Fx", "Fy", "Fz", "Tx", "Ty", "Tz",
        "FPx", "FPy", "FPz", "TPx", "TPy", "TPz"
    });
    for (const word& col : cols)
    {
        writeTabbed(os, col);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

const Foam::dictionary& Foam::fv::rigidBodyPenalisation::checked
(
    const dictionary& dict,
    const word& modelType
)
{
    const wordList coeffEntries
    ({
        "U", "rho", "p", "nu", "alpha", "penalty", "coefficient",
        "smoothingWidth", "virtualMassCoeff", "rhoRef", "displaceLiquid",
        "displacementPasses", "properties"
    });
    const wordList optionEntries({"type", "active", "log"});
    const word coeffsName(modelType + "Coeffs");

    if (dict.isDict(coeffsName))
    {
        wordList valid(optionEntries);
        valid.append(coeffsName);
        Foam::checkEntries(dict, valid);
        Foam::checkEntries(dict.subDict(coeffsName), coeffEntries);
    }
    else
    {
        Foam::checkEntries(dict, optionEntries, coeffEntries);
    }

    return dict;
}


Foam::fv::rigidBodyPenalisation::rigidBodyPenalisation
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, checked(dict, modelType), mesh),
    functionObjects::writeFile(mesh, "rigidBody", "rigidBody"),
    UName_(coeffs_.getOrDefault<word>("U", "U")),
    rhoName_(coeffs_.getOrDefault<word>("rho", "rho")),
    pName_(coeffs_.getOrDefault<word>("p", "p")),
    nuName_(coeffs_.getOrDefault<word>("nu", "nu")),
    alphaName_(coeffs_.getOrDefault<word>("alpha", "alpha.water")),
    penalty_(coeffs_.getOrDefault<scalar>("penalty", 1e4)),
    fractionHold_(false),
    body_(),
    displacement_(),
    displacedBefore_(false),
    chi_
    (
        IOobject
        (
            "chi",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        ),
        mesh,
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    stepIndex_(-1),
    pending_(false),
    Pin0_(Zero),
    Lin0_(Zero),
    Pin_(Zero),
    Lin_(Zero),
    force_(Zero),
    torque_(Zero),
    particleForce_(Zero),
    particleTorque_(Zero),
    trialTime_(mesh.time().value())
{
    fieldNames_.setSize(1, UName_);
    if (coeffs_.getOrDefault<bool>("displaceLiquid", true))
    {
        const label nPasses =
            coeffs_.getOrDefault<label>("displacementPasses", 200);
        if (nPasses < 1)
        {
            FatalIOErrorInFunction(coeffs_)
                << "Entry 'displacementPasses' is " << nPasses
                << ": it must be at least 1" << nl << exit(FatalIOError);
        }
        displacement_.reset(new liquidDisplacement(mesh, nPasses));
        fieldNames_.append(alphaName_);
    }
    applied_.setSize(fieldNames_.size(), false);

    if (!(penalty_ > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'penalty' is " << penalty_ << ": it must be positive"
            << nl << exit(FatalIOError);
    }

    const word coeffType(coeffs_.getOrDefault<word>("coefficient", "penalty"));
    if (coeffType == "fraction")
    {
        fractionHold_ = true;
    }
    else if (coeffType != "penalty")
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'coefficient' is '" << coeffType << "': expected"
            << " penalty (kappa = penalty chi) or fraction"
            << " (kappa = min(chi/(1 - chi), penalty))" << nl
            << exit(FatalIOError);
    }

    const scalar smoothingWidth =
        coeffs_.getOrDefault<scalar>("smoothingWidth", 1);
    if (!(smoothingWidth > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'smoothingWidth' is " << smoothingWidth
            << ": it must be positive" << nl << exit(FatalIOError);
    }

    const scalar virtualMassCoeff =
        coeffs_.getOrDefault<scalar>("virtualMassCoeff", 1);
    if (virtualMassCoeff < 0)
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'virtualMassCoeff' is " << virtualMassCoeff
            << ": it must not be negative" << nl << exit(FatalIOError);
    }

    const volScalarField* rhoPtr =
        mesh.findObject<volScalarField>(rhoName_);
    scalar rhoRef = 0;
    if (coeffs_.found("rhoRef"))
    {
        rhoRef = coeffs_.get<scalar>("rhoRef");
    }
    else if (rhoPtr)
    {
        rhoRef = gMax(rhoPtr->primitiveField());
    }
    if (!(rhoRef > 0))
    {
        FatalIOErrorInFunction(coeffs_)
            << "Entry 'rhoRef' is " << rhoRef << " (and no field "
            << rhoName_ << " gives it): it must be positive" << nl
            << exit(FatalIOError);
    }

    // The state of a restart
    IOdictionary state
    (
        IOobject
        (
            "rigidBodyState",
            mesh.time().timeName(),
            "uniform",
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::NO_WRITE,
            false
        )
    );

    Info<< "    rigidBodyPenalisation " << name_ << ": penalty " << penalty_
        << ", coefficient " << coeffType
        << ", smoothingWidth " << smoothingWidth << ", virtualMassCoeff "
        << virtualMassCoeff << ", rhoRef " << rhoRef << endl;

    body_.reset
    (
        new rigidBody
        (
            mesh,
            coeffs_.getOrDefault<word>("properties", "rigidBodyProperties"),
            state,
            smoothingWidth,
            rhoRef,
            virtualMassCoeff
        )
    );

    chi_.primitiveFieldRef() = body_->chi();
    chi_.correctBoundaryConditions();

    if (state.found("insideMomentum"))
    {
        Pin0_ = state.get<vector>("insideMomentum");
        Lin0_ = state.get<vector>("insideAngularMomentum");
    }
    else if (rhoPtr && mesh.foundObject<volVectorField>(UName_))
    {
        insideMomentum
        (
            *rhoPtr,
            mesh.lookupObject<volVectorField>(UName_),
            Pin0_,
            Lin0_
        );
    }

    writePrecision_ = 12;
    writeToFile_ = Pstream::master();
    filePtr_ = createFile("rigidBody");
    writeFileHeader();
}


// * * * * * * * * * * * * * * * * Destructor  * * * * * * * * * * * * * * * //

Foam::fv::rigidBodyPenalisation::~rigidBodyPenalisation()
{
    if (pending_)
    {
        commit();
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fv::rigidBodyPenalisation::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    checkStep();

    const volVectorField& U = eqn.psi();
    const vectorField& C = mesh_.C().primitiveField();
    const scalarField& chi = chi_.primitiveField();
    const scalar deltaT = mesh_.time().deltaTValue();

    volScalarField::Internal coeff
    (
        IOobject(name_ + ":coeff", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar(dimDensity/dimTime, Zero)
    );
    volVectorField::Internal Ub
    (
        IOobject(name_ + ":Ub", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector(dimVelocity, Zero)
    );

    forAll(chi, celli)
    {
        if (chi[celli] > 0)
        {
            coeff[celli] = rho[celli]*holdCoeff(chi[celli])/deltaT;
            Ub[celli] = body_->velocity(C[celli]);
        }
    }

    eqn -= fvm::Sp(coeff, U);
    eqn += coeff*Ub;
}


void Foam::fv::rigidBodyPenalisation::correct(volVectorField& U)
{
    checkStep();

    const volScalarField& rho = mesh_.lookupObject<volScalarField>(rhoName_);
    const vectorField& C = mesh_.C().primitiveField();
    const scalarField& V = mesh_.V().field();
    const scalarField& chi = chi_.primitiveField();
    const rigidBody::kinematics& k = body_->current();
    const scalar deltaT = mesh_.time().deltaTValue();
    const vector g(gravity());

    vector Fpen(Zero);
    vector Tpen(Zero);
    scalar Min = 0;
    scalar Vin = 0;
    vector Sin(Zero);
    vector Pin(Zero);
    vector Lin(Zero);

    forAll(chi, celli)
    {
        if (chi[celli] > 0)
        {
            const vector r(body_->arm(C[celli], k));
            const scalar m = chi[celli]*rho[celli]*V[celli];
            const vector Ub(k.v + (k.omega ^ r));
            const vector f
            (
                rho[celli]*holdCoeff(chi[celli])/deltaT*V[celli]
               *(U[celli] - Ub)
            );

            Fpen += f;
            Tpen += (r ^ f);
            Min += m;
            Vin += chi[celli]*V[celli];
            Sin += m*r;
            Pin += m*U[celli];
            Lin += (r ^ (m*U[celli]));
        }
    }
    reduce(Fpen, sumOp<vector>());
    reduce(Tpen, sumOp<vector>());
    reduce(Min, sumOp<scalar>());
    reduce(Vin, sumOp<scalar>());
    reduce(Sin, sumOp<vector>());
    reduce(Pin, sumOp<vector>());
    reduce(Lin, sumOp<vector>());

    if (Vin < 0.9*body_->volume())
    {
        // There is no contact model: a body that runs into a wall leaves
        // the mesh, loses the fluid that carries it and would blow up
        FatalErrorInFunction
            << "Rigid body " << name_ << " at " << k.centre << " covers only "
            << Vin/body_->volume() << " of its volume on the mesh at time "
            << mesh_.time().timeName() << ": it has run into a boundary,"
            << " and there is no body-wall contact model" << nl
            << exit(FatalError);
    }

    force_ = Fpen - Min*g + (Pin - Pin0_)/deltaT;
    torque_ = surfaceTorque(rho, U);
    particleForce_ = body_->impulse()/deltaT;
    particleTorque_ = body_->angularImpulse()/deltaT;
    if (debug)
    {
        Info<< "    rigidBodyPenalisation " << name_ << ": F_pen " << Fpen
            << " -M_in g " << -Min*g << " dP_in/dt " << (Pin - Pin0_)/deltaT
            << nl << "    T_pen " << Tpen << " -S_in x g " << -(Sin ^ g)
            << " dL_in/dt " << (Lin - Lin0_)/deltaT << " v x P_in "
            << (k.v ^ Pin) << nl << "    inside-fluid torque "
            << Tpen - (Sin ^ g) + (Lin - Lin0_)/deltaT + (k.v ^ Pin)
            << " surface torque " << torque_ << endl;
    }
    Pin_ = Pin;
    Lin_ = Lin;
    trialTime_ = mesh_.time().value();

    body_->solve
    (
        force_,
        torque_,
        g,
        deltaT,
        mesh_.time().deltaT0Value(),
        trialTime_
    );
    pending_ = true;

    if (mesh_.time().writeTime())
    {
        writeState();
    }
}


void Foam::fv::rigidBodyPenalisation::correct(volScalarField& alpha)
{
    if (!displacement_.valid())
    {
        return;
    }

    checkStep();

    const vectorField& C = mesh_.C().primitiveField();
    const rigidBody::kinematics& k = body_->current();
    const bodyShape& shape = body_->shape();

    // The body at the end of the step if it kept its velocity: the liquid
    // in the cells it sweeps over in the step goes out too
    rigidBody::kinematics ahead(k);
    ahead.centre += k.v*mesh_.time().deltaTValue();
    const scalarField chiSwept(max(chi_.primitiveField(), body_->chi(ahead)));

    // Signed distance to the swept body
    scalarField d(C.size());
    forAll(C, celli)
    {
        d[celli] = min
        (
            shape.signedDistance(k.Q.T() & body_->arm(C[celli], k)),
            shape.signedDistance(k.Q.T() & body_->arm(C[celli], ahead))
        );
    }

    const liquidDisplacement::result res =
        displacement_->displace(alpha, chiSwept, d, gravity());

    // A body that starts under water with alpha 1 inside it is emptied at
    // once: its volume of liquid goes out, the level rises and the liquid
    // is stirred (a neutral body then drifts)
    const scalar startFraction = res.taken/body_->volume();
    if (!displacedBefore_ && startFraction > 0.1)
    {
        WarningInFunction
            << "Body " << name_ << " starts holding liquid of "
            << 100*startFraction << "% of its volume (alpha inside the"
            << " body): the displacement pushes it out in the first step,"
            << " which raises the level and stirs the liquid." << nl
            << "    Start with " << alphaName_ << " 0 inside the body"
            << " (e.g. setFields with the body's region) or set"
            << " displaceLiquid no in the coefficients of " << name_
            << " (system/fvOptions)." << endl;
    }
    displacedBefore_ = true;

    if (res.taken > 0)
    {
        Info<< "    rigidBodyPenalisation " << name_ << ": liquid displaced "
            << res.taken/body_->volume() << " of the body's volume, "
            << res.returned/body_->volume() << " found no room, "
            << res.passes << " passes" << endl;
    }
}


bool Foam::fv::rigidBodyPenalisation::read(const dictionary& dict)
{
    if (option::read(checked(dict, modelType_)))
    {
        penalty_ = coeffs_.getOrDefault<scalar>("penalty", penalty_);
        return true;
    }
    return false;
}


// ************************************************************************* //
