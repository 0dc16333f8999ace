#!/usr/bin/python3
"""Looks at a head with SliceCast in an interactive VTK window.

    /usr/bin/python3 Examples/Python/view_head.py [VOLUME.nii.gz] [--size N] [--smoke]

Drag with the left button to rotate, the right to zoom, the middle to pan; q quits. While a
button is down the interactor asks for 15 frames a second and the mapper lowers its image
resolution to meet it (AutoAdjustSampleDistances); the still frame on release is at full
quality. --smoke opens the window, drags across it with events sent through the
interactor, prints the image sample distance of each frame and exits (the
SliceCast.Python.View test).
"""
import argparse
import sys

import vtkmodules.vtkInteractionStyle  # noqa: F401 (the interactor styles' factories)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
import vtkmodules.vtkRenderingVolumeOpenGL2  # noqa: F401
from vtkmodules.vtkInteractionStyle import vtkInteractorStyleTrackballCamera
from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderWindowInteractor

from render_head import COLIN27, face, head_scene
from slicecast import vtkSliceCastVolumeMapper


def smoke(interactor, window, mapper):
    """A scripted drag: press, 8 moves, release; returns 0 when the drag's frames were
    coarser than the still frames before and after it."""
    width, height = window.GetSize()
    interactor.SetEventInformation(width // 2, height // 2)
    interactor.InvokeEvent("LeftButtonPressEvent")
    drag = []
    for step in range(1, 9):
        interactor.SetEventInformation(width // 2 + 6 * step, height // 2)
        interactor.InvokeEvent("MouseMoveEvent")
        drag.append(mapper.GetLastImageSampleDistance())
    interactor.InvokeEvent("LeftButtonReleaseEvent")
    still = mapper.GetLastImageSampleDistance()
    print("drag frames, image sample distance: " + " ".join(f"{d:.2f}" for d in drag))
    print(f"still frame after release: {still:.2f}")
    ok = max(drag) > 1.0 and still == mapper.GetImageSampleDistance()
    print("coarser while dragging, full resolution when still: " + ("yes" if ok else "no"))
    return 0 if ok else 1


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("volume", nargs="?", default=COLIN27)
    parser.add_argument("--size", type=int, default=512)
    parser.add_argument("--smoke", action="store_true")
    args = parser.parse_args()

    mapper = vtkSliceCastVolumeMapper()
    reader, volume, renderer = head_scene(args.volume, mapper)
    window = vtkRenderWindow()
    window.SetSize(args.size, args.size)
    window.SetWindowName("SliceCast")
    window.AddRenderer(renderer)
    face(renderer, 30.0)

    interactor = vtkRenderWindowInteractor()
    interactor.SetRenderWindow(window)
    interactor.SetInteractorStyle(vtkInteractorStyleTrackballCamera())
    interactor.SetDesiredUpdateRate(15 if not args.smoke else 10000)
    interactor.SetStillUpdateRate(0.001)
    interactor.Initialize()
    window.Render()
    if args.smoke:
        return smoke(interactor, window, mapper)
    interactor.Start()
    return 0


if __name__ == "__main__":
    sys.exit(main())
