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
    Foam::fv::rigidBodyPenalisation

Description
    Immersed rigid body by volume penalisation (Brinkman penalisation,
    Angot, Bruneau & Fabrie 1999, Numer. Math. 81, 497-520) on the fixed
    grid, with the body's motion coupled both ways.

    The momentum equation gets the implicit source
    \verbatim
        - rho kappa(chi)/deltaT (U - U_b),    U_b = v + omega x (x - c)
    \endverbatim
    with chi the body's smoothed solid fraction (rigidBody, bodyShape).
    Against the cell's inertia rho/deltaT a cell keeps the share
    kappa/(1 + kappa) of the velocity change towards U_b in a step.
    coefficient penalty (default): kappa = penalty chi, the plain Brinkman
    term; every cell with chi > 1/penalty moves with the body, so the body
    acts about half a smoothing width larger than it is, and the liquid
    stays out of it.  coefficient fraction: kappa = min(chi/(1 - chi),
    penalty), a cell keeps the share chi, the effective no-slip surface is
    the chi = 1/2 contour, the body's own.  Measured (bench/rigidBody,
    sphere ten cells across at Re 20, moving 0.37 cells per step):
    terminal speed 9.4% below the drag curve with fraction, 15.4% with
    penalty (7.5% with half the step); but a body falling into the pool
    takes in liquid through the softer band (alpha in its core 0.095
    against 0.021 with penalty, tests/test_rigid_body.py).  The error
    grows with the share of a cell the body moves per step: keep it below
    ~0.2 (maxCo, maxDeltaT).

    The source enters interFoam's UEqn through fvOptions(rho, U) as
    fvm::Sp: the coefficient goes to the diagonal, so to UEqn.A() and rAU,
    and rho kappa/deltaT U_b to UEqn.H(); pEqn.H builds HbyA = rAU H and
    U = HbyA - rAU grad(p_rgh)...: in the body rAU is about deltaT/(rho
    penalty), the pressure cannot drive the flow and U = U_b there, as in
    explicitPorositySource, whose resistance is also a matrix source.
    No solver file changes.

    Force and torque on the body.  The penalisation holds the fluid inside
    the body; what it exerts on that fluid is minus F_pen,
    \verbatim
        F_pen = sum_cells rho kappa/deltaT (U - U_b) V
    \endverbatim
    The momentum balance of the chi-weighted fluid inside the body then gives
    the force of the outside fluid on the body's surface (pressure, viscous
    stress and hence buoyancy) as
    \verbatim
        F = F_pen - M_in g + d/dt P_in,
        M_in = sum rho chi V,  P_in = sum rho chi U V
    \endverbatim
    (Kempe & Froehlich 2012, J. Comput. Phys. 231, 3663-3684, eq. 13).
    The torque about the centre c is that of the stress of the outside
    fluid: the pressure on the smoothed surface, whose area element is
    -grad(chi) dV, and the viscous stress on a shell in the free fluid just
    outside the smoothing band (the cells with chi > 0 move with the body
    and carry no shear; in a steady flow the shell passes on the torque of
    the surface),
    \verbatim
        T = - sum_cells p (x - c) x dA + sum_cells (x - c) x (tau & dA_s),
        dA = -(n & grad(chi)) n V,  tau = rho nu (grad(U) + grad(U)^T),
        dA_s = w(d) n V,  w = d/dd of a fraction smoothed over 2h at 4h
    \endverbatim
    with n the shape's own outward normal at the cell centre (so the
    pressure has no torque on a sphere or a cylinder, whatever the grid),
    d the signed distance, h the smoothing half width and p, nu
    interFoam's pressure and mixture viscosity.  A cylinder turned in a
    viscous liquid gets 1.03 times the Stokes torque 4 pi mu omega r^2
    (tests/test_rigid_body.py).  The momentum balance of the inside fluid
    would give the torque as T_pen - S_in x g + d/dt L_in + v x P_in
    (S_in, L_in its first moment and angular momentum about c), but at a
    free surface the inside fluid is water below and air above, its
    gravity torque and holding torque are each ~1e3 times the stress
    torque and do not cancel on the grid: a floating cylinder released
    symmetrically spun up to 3.8 rad/s with it, 0.01 rad/s with the
    surface stress.

    Gravity and buoyancy: interFoam carries gravity as -gh grad(rho) in the
    pressure equation, so neither F_pen nor the pressure alone is the
    buoyancy.  In still water around a body at rest F_pen = 0 (nothing to
    hold) and F = -M_in g: the weight of the fluid the body displaces, which
    is the buoyancy; with the body's weight m g added (rigidBody, with m =
    density sum chi V on the same cells) the net force is (m - M_in) g,
    zero at neutral buoyancy.  If the fluid inside differs from the outside
    (air carried under water), F_pen carries the pressure difference.  The
    test tests/test_rigid_body.py checks both.

    Time stepping.  During a step the body is where it was at the start of
    the step (chi and U_b fixed).  Every fvOptions.correct(U) (after each
    pressure corrector) computes F, T and the body's state at the end of the
    step by sixDoFRigidBodyMotion from the state of the start of the step;
    the last call of the step holds the final values.  The first source
    assembly of the next step accepts that state, writes a line to
    postProcessing/rigidBody/<startTime>/rigidBody.dat and recomputes chi.
    At write times the end-of-step state goes to <time>/uniform/
    rigidBodyState (full precision, read back on restart, so the body
    continues exactly) and chi of that state to <time>/chi.  Sums are over
    all processors (reduce), and sixDoFRigidBodyMotion integrates on the
    master and scatters the state, so every processor moves the body the
    same way.

    Defaults.  penalty 1e4: inside the body the slip U - U_b is about
    deltaT f/(rho penalty) for a net force density f, i.e. 1e-4 of the
    velocity change a free fluid would get in the step (water inside); air
    inside under water (f/rho ~ 1000 g) slips ~ 1e-3 m/s at deltaT 1e-3 s.
    Larger penalties make the pressure matrix stiffer inside the body without
    a visible gain.  smoothingWidth 1: chi goes from 1 to 0 over one cell
    width.  virtualMassCoeff 1: stabilises the lagged added mass of up to
    rhoRef V (a cylinder's; a sphere's is half of it) for any density ratio
    and cancels in a steady motion.  rhoRef: the largest density in the
    domain at the start (the liquid's).

    The liquid stays out of the body.  The penalised velocity carries the
    cells the body covers, and what is in them, with the body: a body
    rising through the surface would keep the water in its top.  After the
    alpha equation (fvOptions.correct(alpha1) in hybridInterFoam; interFoam
    does not call it) liquidDisplacement moves the liquid volume chi alpha V
    of every cell the body covers out of it and up around it to the first
    cells with room, conservatively, and the solver updates alpha2 and
    rho.  chi there
    is the larger of the step's and that of the body moved on by v deltaT,
    so that the cells the body sweeps over in the step are cleared too (a
    2D body falling into the pool at ~0.37 cells per step: up to 0.99% of
    its core in liquid at the write times, the end-of-step state, with the
    step's chi only; 0.07% so).

    The particles of sphCloud do not collide with the body yet: they can use
    rigidBody::nearestSurface() (inside or not, nearest surface point,
    outward normal, body velocity), reached through body() or the registry
    (object "rigidBody" of the mesh).

Usage
    system/controlDict: libs ("librigidBodies.so");
    system/fvOptions:
    \verbatim
    body
    {
        type            rigidBodyPenalisation;
        active          yes;

        rigidBodyPenalisationCoeffs
        {
            properties      rigidBodyProperties;  // constant/<properties>
            U               U;
            rho             rho;
            p               p;          // pressure, for the torque
            nu              nu;         // mixture viscosity, for the torque
            penalty         1e4;        // largest kappa
            coefficient     penalty;    // or fraction
            smoothingWidth  1;          // chi smoothing [cell widths]
            virtualMassCoeff 1;
            // rhoRef       1000;       // default: max(rho) at the start
            alpha           alpha.water; // liquid fraction
            displaceLiquid  yes;        // move the liquid out of the body
            displacementPasses 200;     // most passes of that walk
        }
    }
    \endverbatim
    and constant/rigidBodyProperties as described in rigidBody.H.  With
    DebugSwitches { rigidBodyPenalisation 1; } in system/controlDict every
    correction prints the terms of the force, the inside fluid's torque
    balance and the surface torque.

SourceFiles
    rigidBodyPenalisation.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBodyPenalisation_H
#define rigidBodyPenalisation_H

#include "fvOption.H"
#include "writeFile.H"
#include "rigidBody.H"
#include "liquidDisplacement.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

/*---------------------------------------------------------------------------*\
                    Class rigidBodyPenalisation Declaration
\*---------------------------------------------------------------------------*/

class rigidBodyPenalisation
:
    public option,
    public functionObjects::writeFile
{
    // Private Data

        //- Names of the velocity, density, pressure and kinematic
        //  viscosity fields
        word UName_;
        word rhoName_;
        word pName_;
        word nuName_;

        //- Name of the liquid fraction the body displaces
        word alphaName_;

        //- Largest penalisation coefficient kappa (cells inside)
        scalar penalty_;

        //- kappa = min(chi/(1 - chi), penalty) (coefficient fraction)
        //  rather than penalty chi
        bool fractionHold_;

        //- The body
        autoPtr<rigidBody> body_;

        //- Moves the liquid out of the body after the alpha equation
        //  (none with displaceLiquid no)
        autoPtr<liquidDisplacement> displacement_;

        //- Whether the displacement has acted since the run started (the
        //  first call warns when the body starts full of liquid)
        bool displacedBefore_;

        //- Solid fraction of the current step
        volScalarField chi_;

        //- Time index of the step whose body state is current
        label stepIndex_;

        //- Has solve() given an end-of-step state not yet accepted?
        bool pending_;

        //- Momentum and angular momentum of the fluid inside the body at
        //  the end of the last accepted step, and of the current one
        vector Pin0_;
        vector Lin0_;
        vector Pin_;
        vector Lin_;

        //- Fluid force and torque of the current step
        vector force_;
        vector torque_;

        //- Force and torque of the particles' impacts in this step (the
        //  body's impulses of the last step over this step's deltaT)
        vector particleForce_;
        vector particleTorque_;

        //- End time of the current step
        scalar trialTime_;


    // Private Member Functions

        //- The option's dictionary, after a FatalIOError for an entry of it
        //  (or of its Coeffs sub-dictionary) that it does not read; checked
        //  before fv::option, whose own lookups abort on a wrong kind
        static const dictionary& checked
        (
            const dictionary& dict,
            const word& modelType
        );

        //- Gravity (constant/g)
        vector gravity() const;

        //- Penalisation coefficient kappa (times rho/deltaT) of a cell of
        //  solid fraction chi
        scalar holdCoeff(const scalar chi) const;

        //- Torque about the centre of the pressure and viscous stress on
        //  the smoothed surface
        vector surfaceTorque
        (
            const volScalarField& rho,
            const volVectorField& U
        ) const;

        //- Momentum and angular momentum of the fluid inside the body
        void insideMomentum
        (
            const volScalarField& rho,
            const volVectorField& U,
            vector& P,
            vector& L
        ) const;

        //- Accept the pending state, log it, update chi for a new step
        void checkStep();

        //- Accept the pending end-of-step state and log it
        void commit();

        //- Write the end-of-step state and its chi (write times)
        void writeState() const;

        //- The column header of rigidBody.dat
        void writeFileHeader();


public:

    //- Runtime type information
    TypeName("rigidBodyPenalisation");


    // Constructors

        //- Construct from components
        rigidBodyPenalisation
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    //- Destructor: accepts and logs the last step
    virtual ~rigidBodyPenalisation();


    // Member Functions

        //- The body
        const rigidBody& body() const
        {
            return *body_;
        }

        //- Penalisation source for the momentum equation with density
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        //- After each velocity correction: force, torque, end-of-step state
        virtual void correct(volVectorField& U);

        //- After the alpha equation: the liquid the body covers goes out
        //  and up around it to cells with room (liquidDisplacement)
        virtual void correct(volScalarField& alpha);

        //- Read the coefficients
        virtual bool read(const dictionary& dict);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
