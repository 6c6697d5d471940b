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

#include "entryCheck.H"
#include "error.H"
#include "IOstreams.H"
#include "FlatOutput.H"

#include <cctype>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Levenshtein distance of the lower-case spellings
Foam::label editDistance(const std::string& a, const std::string& b)
{
    const size_t n = b.size();
    Foam::labelList prev(n + 1), cur(n + 1);
    for (size_t j = 0; j <= n; ++j)
    {
        prev[j] = j;
    }
    for (size_t i = 1; i <= a.size(); ++i)
    {
        cur[0] = i;
        const int ca = std::tolower(static_cast<unsigned char>(a[i - 1]));
        for (size_t j = 1; j <= n; ++j)
        {
            const int cb =
                std::tolower(static_cast<unsigned char>(b[j - 1]));
            const Foam::label subst = prev[j - 1] + (ca == cb ? 0 : 1);
            cur[j] = Foam::min(subst, Foam::min(prev[j], cur[j - 1]) + 1);
        }
        prev.transfer(cur);
        cur.setSize(n + 1);
    }
    return prev[n];
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::word Foam::closestEntry
(
    const word& keyword,
    const wordList& candidates
)
{
    word best;
    label bestDist = labelMax;
    for (const word& c : candidates)
    {
        const label d = editDistance(keyword, c);
        if (d < bestDist)
        {
            bestDist = d;
            best = c;
        }
    }
    if (bestDist > max(label(1), label(keyword.size()/3)))
    {
        return word::null;
    }
    return best;
}


Foam::wordList Foam::coeffsNames(const wordList& models)
{
    wordList names(models.size());
    forAll(models, i)
    {
        names[i] = models[i] + "Coeffs";
    }
    return names;
}


void Foam::checkEntries
(
    const dictionary& dict,
    const wordList& valid,
    const wordList& alsoValid,
    const wordList& subDicts
)
{
    for (const entry& e : dict)
    {
        const word key(e.keyword());
        if (valid.found(key) || alsoValid.found(key))
        {
            const bool isSubDict =
                subDicts.found(key) || key.ends_with("Coeffs");
            if (isSubDict != e.isDict())
            {
                OSstream& os = FatalIOError
                (
                    FUNCTION_NAME,
                    __FILE__,
                    __LINE__,
                    dict.name(),
                    e.startLineNumber(),
                    e.endLineNumber()
                );
                os  << "Entry '" << key << "' in " << dict.name();
                if (isSubDict)
                {
                    os  << " must be a sub-dictionary { ... }";
                }
                else
                {
                    os  << " must be a value, not a sub-dictionary";
                }
                os  << nl << exit(FatalIOError);
            }
            continue;
        }

        wordList all(valid);
        all.append(alsoValid);
        const word guess(closestEntry(key, all));

        OSstream& os = FatalIOError
        (
            FUNCTION_NAME,
            __FILE__,
            __LINE__,
            dict.name(),
            e.startLineNumber(),
            e.endLineNumber()
        );
        os  << "Unknown entry '" << key << "' in " << dict.name() << nl;
        if (!guess.empty())
        {
            os  << "Did you mean '" << guess << "'?" << nl;
        }
        os  << "Valid entries: " << flatOutput(valid);
        if (alsoValid.size())
        {
            os  << nl << "and " << flatOutput(alsoValid);
        }
        os  << exit(FatalIOError);
    }
}


void Foam::checkSubDicts(const dictionary& dict, const wordList& keys)
{
    for (const word& key : keys)
    {
        const entry* ePtr = dict.findEntry(key, keyType::LITERAL);
        if (ePtr && !ePtr->isDict())
        {
            FatalIOError
            (
                FUNCTION_NAME,
                __FILE__,
                __LINE__,
                dict.name(),
                ePtr->startLineNumber(),
                ePtr->endLineNumber()
            )   << "Entry '" << key << "' in " << dict.name()
                << " must be a sub-dictionary { ... }" << nl
                << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
