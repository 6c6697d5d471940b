// One step of exchange with the SPH cloud (sphCoupling::evolve) at the end
// of the time step, and what depends on alpha afterwards, as at the end of
// the alpha equation (VoF/alphaEqnSubCycle.H): alpha2, rho, the mixture.
scalar particleVolume = 0;
scalar particleOutflow = 0;

if (sphPtr.valid())
{
    sphPtr->evolve();

    alpha2 = 1.0 - alpha1;
    rho == alpha1*rho1 + alpha2*rho2;
    mixture.correct();

    particleVolume = sphPtr->particleVolume();
    particleOutflow = sphPtr->stepOutflow();
    sphPtr->info();
}
