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
#include "IOstreams.H"
#include "IOField.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const std::size_t Foam::sphParcel::sizeofFields
(
    // Bytes from U_ to the end of UEnd_, the data block of this class:
    // a vector, four scalars, two labels and a vector, declared in that
    // order so that there is no padding between them
    2*sizeof(vector) + 4*sizeof(scalar) + 2*sizeof(label)
);


const Foam::wordList Foam::sphParcel::fieldNames
({
    "U", "volume", "rho", "age", "liquidTime", "originId", "airborne"
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::sphParcel::sphParcel
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    particle(mesh, is, readFields, newFormat),
    U_(Zero),
    volume_(0),
    rho_(0),
    age_(0),
    liquidTime_(0),
    originId_(-1),
    airborne_(0),
    UEnd_(Zero)
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is  >> U_ >> volume_ >> rho_ >> age_ >> liquidTime_
                >> originId_ >> airborne_ >> UEnd_;
        }
        else if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
        {
            // Non-native label or scalar size: read item by item
            is.beginRawRead();

            readRawScalar(is, U_.data(), vector::nComponents);
            readRawScalar(is, &volume_);
            readRawScalar(is, &rho_);
            readRawScalar(is, &age_);
            readRawScalar(is, &liquidTime_);
            readRawLabel(is, &originId_);
            readRawLabel(is, &airborne_);
            readRawScalar(is, UEnd_.data(), vector::nComponents);

            is.endRawRead();
        }
        else
        {
            is.read(reinterpret_cast<char*>(&U_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::sphParcel::readFields(Cloud<sphParcel>& c)
{
    // A field is read when the cloud has particles, or when its file is
    // there: a field of particles whose places are missing is an error,
    // not an empty cloud.  Each must hold one value per particle.
    auto fieldIO = [&c](const word& name)
    {
        IOobject io(c.fieldIOobject(name, IOobject::MUST_READ));
        if (!c.size() && !io.typeHeaderOk<regIOobject>(false))
        {
            io.readOpt() = IOobject::NO_READ;
        }
        return io;
    };
    auto checkSize = [&c](const regIOobject& field, const label n)
    {
        if (n != c.size())
        {
            FatalErrorInFunction
                << field.objectPath() << " holds " << n << " values for the "
                << c.size() << " particles of cloud " << c.name()
                << " (the particles placed by its coordinates or positions)"
                << exit(FatalError);
        }
    };
    auto read = [](const IOobject& io)
    {
        return io.readOpt() == IOobject::MUST_READ;
    };

    // Foam::particle's own fields, as particle::readFields reads them (an
    // older cloud may have neither)
    IOobject procIO(fieldIO("origProcId"));
    IOobject idIO(fieldIO("origId"));
    const bool hasOrig =
        procIO.typeHeaderOk<regIOobject>(false)
     || idIO.typeHeaderOk<regIOobject>(false);
    IOField<label> origProcId(procIO, hasOrig && read(procIO));
    IOField<label> origId(idIO, hasOrig && read(idIO));
    if (hasOrig)
    {
        checkSize(origProcId, origProcId.size());
        checkSize(origId, origId.size());
    }

    IOField<vector> U(fieldIO("U"), read(fieldIO("U")));
    checkSize(U, U.size());

    IOField<scalar> volume(fieldIO("volume"), read(fieldIO("volume")));
    checkSize(volume, volume.size());

    IOField<scalar> rho(fieldIO("rho"), read(fieldIO("rho")));
    checkSize(rho, rho.size());

    IOField<scalar> age(fieldIO("age"), read(fieldIO("age")));
    checkSize(age, age.size());

    IOField<label> originId(fieldIO("originId"), read(fieldIO("originId")));
    checkSize(originId, originId.size());

    // State fields of the absorption step: optional, so that a cloud written
    // by another tool with only the five documented fields can be read
    IOobject liquidTimeIO(fieldIO("liquidTime"));
    const bool hasLiquidTime = liquidTimeIO.typeHeaderOk<regIOobject>(false);
    IOField<scalar> liquidTime(liquidTimeIO, hasLiquidTime);
    if (hasLiquidTime)
    {
        checkSize(liquidTime, liquidTime.size());
    }

    IOobject airborneIO(fieldIO("airborne"));
    const bool hasAirborne = airborneIO.typeHeaderOk<regIOobject>(false);
    IOField<label> airborne(airborneIO, hasAirborne);
    if (hasAirborne)
    {
        checkSize(airborne, airborne.size());
    }

    label i = 0;
    for (sphParcel& p : c)
    {
        if (hasOrig)
        {
            p.origProc() = origProcId[i];
            p.origId() = origId[i];
        }
        p.U_ = U[i];
        p.UEnd_ = U[i];
        p.volume_ = volume[i];
        p.rho_ = rho[i];
        p.age_ = age[i];
        p.originId_ = originId[i];
        p.liquidTime_ = (hasLiquidTime ? liquidTime[i] : 0);
        p.airborne_ = (hasAirborne ? airborne[i] : 0);
        if (p.airborne_ != 0 && p.airborne_ != 1)
        {
            FatalErrorInFunction
                << airborne.objectPath() << ": particle " << i << " of the "
                << c.size() << " of cloud " << c.name() << ": its airborne"
                << " flag " << p.airborne_ << " is neither 0 nor 1"
                << exit(FatalError);
        }
        ++i;
    }
}


void Foam::sphParcel::writeFields(const Cloud<sphParcel>& c)
{
    particle::writeFields(c);

    const label np = c.size();

    IOField<vector> U(c.fieldIOobject("U", IOobject::NO_READ), np);
    IOField<scalar> volume(c.fieldIOobject("volume", IOobject::NO_READ), np);
    IOField<scalar> rho(c.fieldIOobject("rho", IOobject::NO_READ), np);
    IOField<scalar> age(c.fieldIOobject("age", IOobject::NO_READ), np);
    IOField<scalar> liquidTime
    (
        c.fieldIOobject("liquidTime", IOobject::NO_READ),
        np
    );
    IOField<label> originId
    (
        c.fieldIOobject("originId", IOobject::NO_READ),
        np
    );
    IOField<label> airborne
    (
        c.fieldIOobject("airborne", IOobject::NO_READ),
        np
    );

    label i = 0;
    for (const sphParcel& p : c)
    {
        U[i] = p.U_;
        volume[i] = p.volume_;
        rho[i] = p.rho_;
        age[i] = p.age_;
        liquidTime[i] = p.liquidTime_;
        originId[i] = p.originId_;
        airborne[i] = p.airborne_;
        ++i;
    }

    const bool valid = np > 0;

    U.write(valid);
    volume.write(valid);
    rho.write(valid);
    age.write(valid);
    liquidTime.write(valid);
    originId.write(valid);
    airborne.write(valid);
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const sphParcel& p)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const particle&>(p)
            << token::SPACE << p.U_
            << token::SPACE << p.volume_
            << token::SPACE << p.rho_
            << token::SPACE << p.age_
            << token::SPACE << p.liquidTime_
            << token::SPACE << p.originId_
            << token::SPACE << p.airborne_
            << token::SPACE << p.UEnd_;
    }
    else
    {
        os  << static_cast<const particle&>(p);
        os.write
        (
            reinterpret_cast<const char*>(&p.U_),
            sphParcel::sizeofFields
        );
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
