"""What ParaView makes of a run's run.xmf, for tests/app/paraview_test.py; run by pvpython.

Opens run.xmf with ParaView's default reader for it, as a user's File > Open does, reads the
last time step, and saves what it read: every cell array of the fields, the parcels' points and
every point array, to an .npz; and a picture of the solids fraction to a PNG.

  pvpython paraview_view.py RUN_XMF OUT_NPZ OUT_PNG
"""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import (ColorBy, CreateView, GetAnimationScene, GetColorTransferFunction, GetScalarBar,
                             OpenDataFile, SaveScreenshot, Show, Threshold)
from vtk.numpy_interface import dataset_adapter as dsa


def leaves(data):
    """The datasets of a composite data object (fields and parcels), in order."""
    if not data.IsA("vtkCompositeDataSet"):
        return [data]
    found = []
    iterator = data.NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        found.append(iterator.GetCurrentDataObject())
        iterator.GoToNextItem()
    return found


def read_last_step(reader, last):
    reader.UpdatePipeline(last)
    data = leaves(servermanager.Fetch(reader))
    fields = [d for d in data if d.IsA("vtkImageData")]
    parcels = [d for d in data if d.IsA("vtkUnstructuredGrid")]
    assert len(fields) == 1 and len(parcels) == 1, f"expected fields and parcels, read {[d.GetClassName() for d in data]}"
    out = {"time": last, "cells": fields[0].GetNumberOfCells(), "parcel_cells": parcels[0].GetNumberOfCells()}
    f = dsa.WrapDataObject(fields[0])
    for name in f.CellData.keys():
        out["field/" + name] = np.asarray(f.CellData[name])
    p = dsa.WrapDataObject(parcels[0])
    out["points"] = np.asarray(p.Points)
    for name in p.PointData.keys():
        out["parcel/" + name] = np.asarray(p.PointData[name])
    return out, fields[0].GetBounds()


def picture(reader, bounds, png):
    """The solids fraction at the last step, in the x-y plane, the riser upright."""
    view = CreateView("RenderView")
    view.ViewSize = [500, 1000]  # the picture's own size: text is not scaled up
    view.OrientationAxesVisibility = 0
    view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    # The cells that carry the solids fraction: the fields without the parcels' points.
    fields = Threshold(Input=reader, Scalars=["CELLS", "solids_fraction"], LowerThreshold=-1e300,
                       UpperThreshold=1e300)
    display = Show(fields, view)
    ColorBy(display, ("CELLS", "solids_fraction"))
    lut = GetColorTransferFunction("solids_fraction")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    display.RescaleTransferFunctionToDataRange(False, True)
    display.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = "solids fraction", ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.TitleFontSize, bar.LabelFontSize = 16, 14
    bar.RangeLabelFormat = "%-#6.2g"
    bar.WindowLocation = "Any Location"
    bar.Position, bar.ScalarBarLength = [0.66, 0.3], 0.4
    # 1000 px show 1.04 heights; the riser's centre sits 75 px left of the middle, the bar right.
    height = bounds[3] - bounds[2]
    centre = [(bounds[0] + bounds[1]) / 2 + 75 * 1.04 * height / 1000, (bounds[2] + bounds[3]) / 2]
    view.CameraParallelProjection = 1
    view.CameraFocalPoint = centre + [0]
    view.CameraPosition = centre + [1]
    view.CameraViewUp = [0, 1, 0]
    view.CameraParallelScale = 0.52 * height
    SaveScreenshot(png, view, ImageResolution=[500, 1000])


def main(xmf, npz, png):
    reader = OpenDataFile(xmf)
    times = list(reader.TimestepValues)
    out, bounds = read_last_step(reader, times[-1])
    out["time_steps"] = len(times)
    out["reader"] = reader.GetXMLName()
    np.savez(npz, **out)
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = times[-1]
    picture(reader, bounds, png)
    print(f"{out['reader']}: {len(times)} time steps; read at t = {times[-1]} s")


if __name__ == "__main__":
    main(*sys.argv[1:4])
