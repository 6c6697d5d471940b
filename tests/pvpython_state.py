"""Run by ParaView's pvpython, not by pytest (tests/test_viewers.py):
load a state that bin/hybridParaView saved, and at each time given
update every source, report its points, cells, bounds and whether the
state shows it, and save a screenshot of the state's view.

    pvpython tests/pvpython_state.py STATE OUTPUT_DIR TIME[:particles] ...

TIME:particles: the screenshot with the liquid surface hidden.  Prints
one JSON line: the time keeper's times, the scene's play mode and per
time {sources: {name: {points, cells, bounds, visible}}, png}.  The
orientation axes are hidden in the screenshots (their red x axis would
pass for the spray's orange).  Rendering needs an X display with
Debian's ParaView (xvfb-run).
"""

import json
import sys
from pathlib import Path

import paraview.simple as pvs
from paraview import servermanager


def main(argv):
    state, output = argv[1], Path(argv[2])
    pvs.LoadState(state)
    view = pvs.GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    scene = pvs.GetAnimationScene()
    report = {
        "times": list(pvs.GetTimeKeeper().TimestepValues),
        "play_mode": str(scene.PlayMode),
        "at": {},
    }
    surface = pvs.FindSource("liquid surface")
    for key in argv[3:]:
        time, _, only = key.partition(":")
        t = float(time)
        scene.AnimationTime = t
        sources = {}
        for (name, _), source in pvs.GetSources().items():
            source.UpdatePipeline(t)
            info = source.GetDataInformation()
            # (simple.GetRepresentation would make one for a source
            # the state does not show)
            display = servermanager.GetRepresentation(source, view)
            sources[name] = {
                "points": info.GetNumberOfPoints(),
                "cells": info.GetNumberOfCells(),
                "bounds": list(info.GetBounds()),
                "visible": bool(display and display.Visibility),
            }
        hidden = surface is not None and only == "particles"
        if hidden:
            pvs.Hide(surface, view)
        png = output / f"paraview_{time}{'_' + only if only else ''}.png"
        pvs.SaveScreenshot(str(png), view, ImageResolution=[400, 300])
        if hidden:
            pvs.Show(surface, view)
        report["at"][key] = {"sources": sources, "png": str(png)}
    print(json.dumps(report))
    # pvpython 5.11 crashes at exit (SIGSEGV) with a session still open
    pvs.Disconnect()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
