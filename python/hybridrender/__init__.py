"""hybridrender: pictures, a video and exports of a hybridInterFoam case.

The liquid surface (postProcessing/hybridSurface), the SPH particles
(VTK/lagrangian/<cloud>, foamToVTK's) and the rigid body (its shape from
constant/rigidBodyProperties, its state from <time>/uniform/rigidBodyState
or the per-step log postProcessing/rigidBody/<start>/rigidBody.dat),
rendered off-screen with VTK (pyvista): no display is needed.

Modules, one job each:
    case       where a case keeps its surfaces, particles and times
    body       the body's shape and pose, as a triangle mesh
    particles  a time's particles, in or out of the liquid surface
    camera     one camera for every frame, framing the action
    frames     the PNG frames
    video      the frames joined into an mp4 (imageio-ffmpeg's ffmpeg)
    export     PLY files of the body and the particles (for Blender)
    cli        bin/hybridRender's command line
"""
