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
    Foam::sphParcel

Description
    A liquid SPH particle tracked through the finite-volume mesh, carrying
    velocity, volume, density, age, a deterministic origin tag and the state
    that the absorption step needs (airborne flag, time spent in liquid).

    The particle is derived from Foam::particle, so positions are stored in
    barycentric tet coordinates and Cloud<sphParcel>::move transfers it
    across processor patches.  The fields are written by writeFields under
    \<time\>/lagrangian/\<cloud\>/ with the names
    \verbatim
        positions   (Foam::particle)
        U           velocity                    [m/s]
        volume      liquid volume carried       [m^3]
        rho         density                     [kg/m^3]
        age         time since seeding          [s]
        originId    deterministic tag of the seeding cell and time index
        airborne    1 once the particle has been in gas (alpha < alphaAir)
        liquidTime  time spent continuously in liquid since then   [s]
    \endverbatim

    move() tracks the particle by U over the time step without changing U
    (the SPH accelerations are applied by the cloud between moves).
    Walls reflect the normal velocity with the restitution coefficient of
    the trackingData (no sticking); the particle stays inside the mesh since
    the tracking stops on the wall face and continues with the reflected
    velocity.  Non-wall, non-coupled, non-constraint patches (inlets,
    outlets, open atmosphere) remove the particle and add its volume to the
    outflow counter of the trackingData.

    Moving bodies (sphBodyInteractionModel, given to the trackingData) are
    walls too: a particle whose track ends inside a body, or within its
    skin, is tracked on to the surface point plus the skin (through the
    mesh, so walls and processor patches still act on the way), and the
    normal part of its velocity relative to the surface's is reflected with
    the body's restitution (hitBodies).

    What a wall or a body takes from a particle, it gets: the particle's
    momentum change m (U_before - U_after) of the velocity it keeps after
    the step (UEnd in an SPH step) is added to the wall face's normal
    impulse (trackingData::wallImpulse, from which the cloud makes the wall
    pressure of the impacts, sphCloud::impactPressure) or given to the body
    (sphBodyInteractionModel::addImpulse).

    The end velocity of an SPH step (UEnd) is the parcel's own data, not
    the trackingData's.  Cloud::move hands a parcel that reaches a
    processor face in the middle of its track to the neighbouring
    processor (streamed by operator<<, rebuilt by the Istream
    constructor, both with UEnd), and the neighbour finishes the track
    with its own trackingData, one object per processor shared by all its
    parcels, of which nothing crosses.  The end of the track sets U to
    UEnd, reflected by every wall and body met on the way, on whichever
    processor the track ends: so UEnd crosses with the parcel.  It is not
    one of the fields on disk (readFields sets it to U).

Usage
    \verbatim
    sphParcel::trackingData td(cloud, 0.5);     // restitution coefficient
    cloud.move(cloud, td, mesh.time().deltaTValue());
    Info<< "left through open patches: " << td.outflowVolume() << endl;
    \endverbatim

SourceFiles
    sphParcel.C
    sphParcelIO.C

\*---------------------------------------------------------------------------*/

#ifndef sphParcel_H
#define sphParcel_H

#include "particle.H"
#include "IOstream.H"
#include "autoPtr.H"
#include "contiguous.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

// Forward declarations
class sphParcel;
class sphBodyInteractionModel;
Ostream& operator<<(Ostream&, const sphParcel&);

/*---------------------------------------------------------------------------*\
                          Class sphParcel Declaration
\*---------------------------------------------------------------------------*/

class sphParcel
:
    public particle
{
    // Private Data
    //  (order matters: the block from U_ to UEnd_ is read and written
    //  as one contiguous chunk of sizeofFields bytes in binary streams)

        //- Velocity [m/s]
        vector U_;

        //- Liquid volume carried [m^3]
        scalar volume_;

        //- Density [kg/m^3]
        scalar rho_;

        //- Time since seeding [s]
        scalar age_;

        //- Time spent in liquid since the particle was last airborne [s]
        scalar liquidTime_;

        //- Deterministic tag from the seeding cell and time index
        label originId_;

        //- 1 once the particle has been in gas, 0 before
        label airborne_;

        //- Velocity at the end of the current SPH step [m/s].  In a step
        //  with trackingData::endVelocity() the parcel tracks with U_ (the
        //  step's mean velocity) and takes UEnd_ when its track ends; a
        //  wall met on the way reflects both.  Sent with the parcel to
        //  another processor (see Description), not written to disk.
        vector UEnd_;


    // Private Member Functions

        //- U reflected off a wall of unit normal n (out of the domain) it
        //  approaches at Un = U & n > 0, keeping e of Un; no normal part
        //  into the wall is left, round-off included
        static vector reflected
        (
            const vector& U,
            const vector& n,
            const scalar Un,
            const scalar e
        );


public:

    friend class Cloud<sphParcel>;


    //- Tracking data: wall restitution and the outflow volume counter
    class trackingData
    :
        public particle::trackingData
    {
        // Private Data

            //- Coefficient of restitution for the wall-normal velocity
            scalar restitution_;

            //- Parcels end the track with their UEnd velocity
            bool endVelocity_;

            //- Volume [m^3] of particles removed on open patches (local)
            scalar outflowVolume_;

            //- Number of particles removed on open patches (local)
            label nOutflow_;

            //- The moving bodies, or nullptr when there are none
            sphBodyInteractionModel* bodies_;

            //- Normal impulse [N s] given to each boundary face (index
            //  face - nInternalFaces; out of the domain positive), or
            //  nullptr when not collected
            scalarField* wallImpulse_;

            //- Particles put back out of a body in this move
            label nBodyHits_;

            //- Particles that could not be put back out (the surface point
            //  beyond a wall of the mesh)
            label nBodyStuck_;

            //- Particles that ended their step where they were after
            //  face hits without progress (sphParcel::move)
            label nStalled_;

            //- Wall impacts split the particle as a jet splits on a plate
            //  (the cloud's wallImpact jetSplit) instead of reflecting it
            bool jetSplit_;

            //- The particles split off at walls in this move, for the
            //  cloud to add after it (owned until then)
            DynamicList<sphParcel*> splits_;


    public:

        // Constructors

            //- Construct from the cloud and the restitution coefficient
            trackingData
            (
                const Cloud<sphParcel>& cloud,
                const scalar restitution
            );


        // Member Functions

            //- Coefficient of restitution
            scalar restitution() const
            {
                return restitution_;
            }

            //- Whether parcels end the track with their UEnd velocity
            bool endVelocity() const
            {
                return endVelocity_;
            }

            //- Set whether parcels end the track with their UEnd velocity
            void setEndVelocity(const bool b)
            {
                endVelocity_ = b;
            }

            //- Volume removed on open patches on this processor [m^3]
            scalar outflowVolume() const
            {
                return outflowVolume_;
            }

            //- Number of particles removed on open patches on this processor
            label nOutflow() const
            {
                return nOutflow_;
            }

            //- Count a particle of volume v leaving the domain
            void addOutflow(const scalar v)
            {
                outflowVolume_ += v;
                ++nOutflow_;
            }

            //- The moving bodies (nullptr: none)
            sphBodyInteractionModel* bodies() const
            {
                return bodies_;
            }

            void setBodies(sphBodyInteractionModel* bodies)
            {
                bodies_ = bodies;
            }

            //- Collect the walls' normal impulses into the given field of
            //  the boundary faces (nullptr: not collected)
            void setWallImpulse(scalarField* impulse)
            {
                wallImpulse_ = impulse;
            }

            //- Add the normal impulse J [N s] given to boundary face facei
            void addWallImpulse(const label facei, const scalar J)
            {
                if (wallImpulse_)
                {
                    (*wallImpulse_)[facei] += J;
                }
            }

            label nBodyHits() const
            {
                return nBodyHits_;
            }

            label nBodyStuck() const
            {
                return nBodyStuck_;
            }

            void addBodyHit(const bool stuck)
            {
                ++nBodyHits_;
                if (stuck)
                {
                    ++nBodyStuck_;
                }
            }

            label nStalled() const
            {
                return nStalled_;
            }

            //- Whether wall impacts split the particle (jetSplit)
            bool jetSplit() const
            {
                return jetSplit_;
            }

            void setJetSplit(const bool b)
            {
                jetSplit_ = b;
            }

            //- Keep a particle split off at a wall (takes ownership)
            void addSplit(sphParcel* p)
            {
                splits_.append(p);
            }

            //- The particles split off in this move (ownership passes to
            //  the caller, who must add them to the cloud)
            DynamicList<sphParcel*>& splits()
            {
                return splits_;
            }

            void addStalled()
            {
                ++nStalled_;
            }
    };


    // Static Data Members

        //- Size in bytes of the fields
        static const std::size_t sizeofFields;

        //- Names of the fields written besides positions
        static const wordList fieldNames;

        //- Smallest backward share of a wall impact that splits the
        //  particle (wallImpact jetSplit): an impact within about 26
        //  degrees of the wall keeps its volume whole
        static const scalar minSplitShare;


    // Constructors

        //- Construct from a position; finds the cell when celli = -1.
        //  Fields are set to zero (volume, rho and age must be set after)
        sphParcel
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli = -1
        );

        //- Construct from a position and all the fields
        sphParcel
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli,
            const vector& U,
            const scalar volume,
            const scalar rho,
            const label originId
        );

        //- Construct from Istream (used by Cloud reading and by the
        //  parallel transfer in Cloud::move)
        sphParcel
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct and return a clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new sphParcel(*this));
        }

        //- Factory class to read-construct particles (for parallel transfer)
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<sphParcel> operator()(Istream& is) const
            {
                return autoPtr<sphParcel>::New(mesh_, is, true);
            }
        };


    // Member Functions

        // Access

            const vector& U() const
            {
                return U_;
            }

            vector& U()
            {
                return U_;
            }

            //- Velocity at the end of the current SPH step
            const vector& UEnd() const
            {
                return UEnd_;
            }

            //- Velocity at the end of the current SPH step
            vector& UEnd()
            {
                return UEnd_;
            }

            scalar volume() const
            {
                return volume_;
            }

            scalar& volume()
            {
                return volume_;
            }

            scalar rho() const
            {
                return rho_;
            }

            scalar& rho()
            {
                return rho_;
            }

            scalar age() const
            {
                return age_;
            }

            scalar& age()
            {
                return age_;
            }

            scalar liquidTime() const
            {
                return liquidTime_;
            }

            scalar& liquidTime()
            {
                return liquidTime_;
            }

            label originId() const
            {
                return originId_;
            }

            label& originId()
            {
                return originId_;
            }

            bool airborne() const
            {
                return airborne_ != 0;
            }

            //- Mark as airborne (or not)
            void setAirborne(const bool b)
            {
                airborne_ = (b ? 1 : 0);
            }


        // Tracking

            //- Track by U over trackTime; age is advanced by the time
            //  actually tracked.  Returns false if the particle was removed.
            bool move
            (
                Cloud<sphParcel>& cloud,
                trackingData& td,
                const scalar trackTime
            );

            //- Overridable patch hook: open (non-wall, non-coupled,
            //  non-constraint) patches remove the particle and count its
            //  volume as outflow.  Returns true when it handled the patch.
            bool hitPatch(Cloud<sphParcel>& cloud, trackingData& td);

            //- Processor patch: hand over to Cloud::move's transfer
            void hitProcessorPatch(Cloud<sphParcel>& cloud, trackingData& td);

            //- Split at a wall of unit normal nw (out of the domain) as a
            //  jet splits on a plate: this particle goes on along the wall
            //  with (1 + cos beta)/2 of its volume, a new one (kept in td)
            //  back along it with the rest, both at the impact speed, beta
            //  the angle between the velocity and the wall; false (nothing
            //  changed) for a particle moving away, a grazing impact (the
            //  backward share below minSplitShare) or a head-on one
            bool splitOnWall(const vector& nw, trackingData& td);

            //- Wall: reflect the normal velocity with restitution
            void hitWallPatch(Cloud<sphParcel>& cloud, trackingData& td);

            //- Moving bodies: a particle inside one, or within its skin, is
            //  tracked out to the surface and its velocity relative to the
            //  surface reflected (both U and the end velocity)
            void hitBodies(Cloud<sphParcel>& cloud, trackingData& td);


        // Transformations

            //- Rotate the velocity across coupled patches
            virtual void transformProperties(const tensor& T);

            //- Translation: nothing beyond the position
            virtual void transformProperties(const vector& separation);


        // I-O

            //- Read the fields of every particle of the cloud
            static void readFields(Cloud<sphParcel>& c);

            //- Write the fields of every particle of the cloud
            static void writeFields(const Cloud<sphParcel>& c);


    // Ostream Operator

        friend Ostream& operator<<(Ostream&, const sphParcel&);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- Contiguous data for the parallel transfer
template<> struct is_contiguous<sphParcel> : std::true_type {};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
