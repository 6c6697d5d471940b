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
    Foam::rigidBody

Description
    A rigid body moving through a fixed grid: its shape, mass properties and
    motion, the smoothed solid fraction chi it covers in each cell, and
    point queries for other models (inside or not, nearest surface point,
    outward normal, body velocity there).

    The motion is either prescribed (constant velocity and angular velocity
    from the initial state: the position and orientation are functions of
    time only, so they are exact whatever the time steps) or two-way: the
    body follows the fluid force and torque given to solve(), integrated by
    OpenFOAM's sixDoFRigidBodyMotion (its state, its symplectic, Newmark or
    Crank-Nicolson solver, its restraints and constraints).

    Mass and moment of inertia are those of the discrete body, the sums of
    density*chi*V and density*chi*(|r|^2 I - r r) V over the cells at the
    initial position, so that a body at neutral buoyancy weighs exactly what
    the fluid it replaces weighs on this mesh (the force model of
    rigidBodyPenalisation counts that fluid with the same chi).

    Virtual mass (Schwarz, Kempe & Froehlich 2015, J. Comput. Phys. 281,
    591-613): the fluid force reacts to the body's acceleration one step
    late (the penalisation uses the body velocity of the start of the step),
    which makes light bodies unstable.  A mass m_v = C_v rhoRef V (and the
    moment of inertia of that fluid, C_v rhoRef/density J) is added to both
    sides of the equation of motion, implicitly on the left (in the mass
    given to sixDoFRigidBodyMotion) and explicitly on the right
    (m_v (v^n - v^(n-1))/deltaT): the two cancel for a steady motion and a
    lagged added-mass force of up to C_v rhoRef V a no longer amplifies.

    In a mesh one cell deep (2D) the empty component of the distance to the
    centre is dropped, so a sphere is a cylinder along the empty direction,
    a box a prism; forces act in the plane and torques about the empty axis.

Usage
    constant/rigidBodyProperties:
    \verbatim
    shape
    {
        type        sphere;         // or box (length (lx ly lz))
        radius      0.01;
    }
    density         500;            // [kg/m^3], > 0
    centre          (0.1 0.05 0);   // initial centre of mass [m]
    velocity        (0 0 0);        // initial velocity [m/s]
    angularVelocity (0 0 0);        // initial angular velocity [rad/s]
    orientation     (1 0 0 0 1 0 0 0 1);    // optional, body to global
    mode            twoWay;         // or prescribed

    // Optional, twoWay only: passed to sixDoFRigidBodyMotion
    solver          { type symplectic; }
    // restraints   { ... }  constraints { ... }
    \endverbatim

SourceFiles
    rigidBody.C

\*---------------------------------------------------------------------------*/

#ifndef rigidBody_H
#define rigidBody_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "bodyShape.H"
#include "sixDoFRigidBodyMotion.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class rigidBody Declaration
\*---------------------------------------------------------------------------*/

class rigidBody
:
    public regIOobject
{
public:

    // Public Data Types

        //- How the body moves
        enum class motionMode
        {
            twoWay,
            prescribed
        };

        //- Names of the motion modes
        static const Enum<motionMode> motionModeNames;

        //- Position, orientation and velocities at one instant
        struct kinematics
        {
            point centre;
            tensor Q;
            vector v;
            vector omega;
        };

        //- The answer of a point query
        struct surfaceInfo
        {
            //- Is the point inside the body (signed distance < 0)?
            bool inside;

            //- Signed distance to the surface (negative inside) [m]
            scalar distance;

            //- Nearest point of the body surface
            point surfacePoint;

            //- Outward unit normal there
            vector normal;

            //- Body velocity at the surface point
            vector velocity;
        };


private:

    // Private Data

        //- The mesh
        const fvMesh& mesh_;

        //- The body dictionary, constant/rigidBodyProperties
        IOdictionary dict_;

        //- Shape
        autoPtr<bodyShape> shape_;

        //- Motion mode
        motionMode mode_;

        //- Density [kg/m^3]
        scalar density_;

        //- Smoothing width of chi in cell widths
        scalar smoothingWidth_;

        //- Reference (liquid) density for the virtual mass
        scalar rhoRef_;

        //- Virtual mass coefficient
        scalar virtualMassCoeff_;

        //- Width of each cell in the solved directions
        scalarField cellWidth_;

        //- Empty direction of a 2D mesh, or -1
        label emptyDir_;

        //- Discrete volume and mass, and body-frame moment of inertia
        scalar volume_;
        scalar mass_;
        diagTensor inertia_;

        //- Initial state, the reference of prescribed motion
        scalar time0_;
        point centre0_;
        tensor Q0_;
        vector v0_;
        vector omega0_;

        //- State of the body during the current time step
        kinematics current_;

        //- State at the end of the current time step (after solve)
        kinematics trial_;

        //- Velocities one step before current_ (for the virtual mass)
        vector vPrev_;
        vector omegaPrev_;

        //- The rigid-body integrator (twoWay)
        autoPtr<sixDoFRigidBodyMotion> motion_;

        //- Impulse [N s] and angular impulse [N m s] about the centre that
        //  other objects (the particles of a cloud) gave the body in the
        //  last step: a force impulse_/deltaT in this step's solve
        vector impulse_;
        vector angularImpulse_;

        //- Impulses given during this step, for the next step's solve
        vector pendingImpulse_;
        vector pendingAngularImpulse_;


    // Private Member Functions

        //- Width of each cell in the solved directions
        void calcCellWidths();

        //- Discrete volume, mass and inertia at current_
        void calcMassProperties();

        //- Build the sixDoFRigidBodyMotion
        void createMotion(const dictionary& stateDict);

        //- Prescribed state at time t
        kinematics prescribed(const scalar t) const;


public:

    //- Runtime type information
    TypeName("rigidBody");


    // Constructors

        //- Construct from constant/<dictName> and a saved state (empty
        //  for a new run)
        rigidBody
        (
            const fvMesh& mesh,
            const word& dictName,
            const dictionary& stateDict,
            const scalar smoothingWidth,
            const scalar rhoRef,
            const scalar virtualMassCoeff
        );


    //- Destructor
    virtual ~rigidBody() = default;


    // Member Functions

        // Access

            //- Shape
            const bodyShape& shape() const
            {
                return *shape_;
            }

            //- Motion mode
            motionMode mode() const
            {
                return mode_;
            }

            //- Density
            scalar density() const
            {
                return density_;
            }

            //- Discrete volume and mass
            scalar volume() const
            {
                return volume_;
            }

            scalar mass() const
            {
                return mass_;
            }

            //- Body-frame moment of inertia
            const diagTensor& momentOfInertia() const
            {
                return inertia_;
            }

            //- State during the current time step
            const kinematics& current() const
            {
                return current_;
            }

            //- State at the end of the current time step (after solve)
            const kinematics& trial() const
            {
                return trial_;
            }

            //- Empty direction of a 2D mesh, or -1
            label emptyDir() const
            {
                return emptyDir_;
            }

            //- Half width h of the smoothing of chi in a cell [m]: chi goes
            //  from 1 to 0 for signed distances from -h to h
            scalar smoothingHalfWidth(const label celli) const
            {
                return 0.5*smoothingWidth_*cellWidth_[celli];
            }


        // Geometry (at the current state unless given)

            //- Arm from the centre to a point (2D: in the plane)
            vector arm(const point& x, const kinematics& k) const;

            //- Body-frame coordinates of a global point
            point localPoint(const point& x, const kinematics& k) const;

            //- Solid fraction of every cell
            tmp<scalarField> chi(const kinematics& k) const;

            tmp<scalarField> chi() const
            {
                return chi(current_);
            }

            //- Rigid-body velocity v + omega x (x - c) at a point
            vector velocity(const point& x, const kinematics& k) const;

            vector velocity(const point& x) const
            {
                return velocity(x, current_);
            }

            //- Is a point inside the body?
            bool inside(const point& x, const kinematics& k) const;

            bool inside(const point& x) const
            {
                return inside(x, current_);
            }

            //- Inside or not, signed distance, nearest surface point, its
            //  outward normal and the body velocity there: the query the
            //  particle cloud uses for collisions (sphRigidBodyWall)
            surfaceInfo nearestSurface
            (
                const point& x,
                const kinematics& k
            ) const;

            surfaceInfo nearestSurface(const point& x) const
            {
                return nearestSurface(x, current_);
            }


        // Motion

            //- Move the body to the end of the time step from the state of
            //  its start: prescribed, or from the fluid force and torque
            //  (without gravity; the body's weight is added here).  May be
            //  called again in the same step: it starts from the same state
            void solve
            (
                const vector& fluidForce,
                const vector& fluidTorque,
                const vector& g,
                const scalar deltaT,
                const scalar deltaT0,
                const scalar time
            );

            //- Accept the state computed by solve() as the new current one;
            //  the impulses given during the step become the next step's
            void commit();

            //- Give the body an impulse J [N s] and an angular impulse L
            //  [N m s] about its centre, the same on every processor (a
            //  sum over them).  Received after this step's solve, they act
            //  in the next step's solve as a force J/deltaT and a torque
            //  L/deltaT (twoWay; a prescribed body ignores them)
            void addImpulse(const vector& J, const vector& L);

            //- The impulses given during this step (for the next solve)
            const vector& pendingImpulse() const
            {
                return pendingImpulse_;
            }

            const vector& pendingAngularImpulse() const
            {
                return pendingAngularImpulse_;
            }

            //- The impulses of this step's solve
            const vector& impulse() const
            {
                return impulse_;
            }

            const vector& angularImpulse() const
            {
                return angularImpulse_;
            }

            //- On a restart: the impulses that the run, had it gone on,
            //  would have used in its next solve (pendingImpulse() as it
            //  was written)
            void restoreImpulse(const vector& J, const vector& L);


        // I-O

            //- Write the end-of-step state (trial) to a dictionary
            void writeState(dictionary& dict) const;

            //- No regIOobject output of its own
            virtual bool writeData(Ostream&) const
            {
                return true;
            }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
