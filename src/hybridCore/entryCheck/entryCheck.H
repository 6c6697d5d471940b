/*---------------------------------------------------------------------------*\
  hybridInterFoam: VOF grid + SPH particles, built on OpenFOAM v1912
-------------------------------------------------------------------------------
License
    This file is part of hybridInterFoam.

    hybridInterFoam is free software: you can redistribute it and/or modify
    it under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.  See the file COPYING.

Function
    Foam::checkEntries

Description
    The one check that a project dictionary holds only the entries its
    reader knows: an unknown keyword (a misspelt optional entry, which would
    otherwise fall back to its default without a word) is a FatalIOError
    naming the file, the line and the entry, listing the valid entries and
    the closest one ("did you mean").  An entry of the wrong kind (a value
    where a sub-dictionary is read, or the other way round) is an error
    too, rather than OpenFOAM's abort with a stack trace.

    Every dictionary the project reads calls it once, with the full list of
    the entries it may read.  Sub-dictionaries are checked by their own
    readers.

Usage
    \verbatim
    // Entries solution and subModels are sub-dictionaries
    checkEntries
    (
        dict,
        {"active", "solution", "subModels"},
        wordList(),
        {"solution", "subModels"}
    );

    // A dictionary of sub-models also takes <model>Coeffs of every model
    // its selection tables know (kept for models not selected now)
    checkEntries(subModels, valid, coeffsNames(seedingModel::...Toc()));
    \endverbatim

SourceFiles
    entryCheck.C

\*---------------------------------------------------------------------------*/

#ifndef entryCheck_H
#define entryCheck_H

#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Fatal IO error (naming the file and entry) for the first entry of dict
//  that its reader does not know: a keyword in neither valid nor alsoValid
//  (e.g. coeffsNames), a sub-dictionary where a value is read (any entry
//  not in subDicts and not named \<model\>Coeffs), or a value where a
//  sub-dictionary is read (the entries of subDicts and \<model\>Coeffs).
//  Without these, OpenFOAM's lookups abort with a stack trace.
void checkEntries
(
    const dictionary& dict,
    const wordList& valid,
    const wordList& alsoValid = wordList(),
    const wordList& subDicts = wordList()
);

//- Fatal IO error for each of keys that dict holds as something other than
//  a sub-dictionary (for a dictionary not checked as a whole)
void checkSubDicts(const dictionary& dict, const wordList& keys);

//- The \<model\>Coeffs keyword of each model name
wordList coeffsNames(const wordList& models);

//- Of the candidates, the one closest to keyword (case-insensitive edit
//  distance), or an empty word if none is within a third of its length
word closestEntry(const word& keyword, const wordList& candidates);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
