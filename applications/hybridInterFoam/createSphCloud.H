// The SPH cloud and its exchange with the grid (see sphCoupling.H), made
// only when constant/sphCloudProperties exists and says active (default):
// otherwise nothing is made and the run is interFoam's.
autoPtr<sphCoupling> sphPtr;

if (sphCloud::propertiesExist(mesh))
{
    sphPtr.reset
    (
        new sphCoupling
        (
            alpha1, U, rho, rho1.value(), rho2.value(), g.value()
        )
    );

    if (!sphPtr->active())
    {
        sphPtr.clear();
    }
}
else
{
    Info<< "No constant/" << sphCloud::propertiesName
        << ": running without particles" << nl << endl;
}
