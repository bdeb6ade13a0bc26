"""Show a run's disks in ParaView: every disk to scale, coloured by a field, with the rings.

    pvbatch workflow/scripts/paraview_disks.py RUN.xdmf [--field vt|spin|species|angular_velocity]
            [--time T] [--screenshot OUT.png] [--size 1000 800]
    SHEARCELL_XDMF=RUN.xdmf [SHEARCELL_FIELD=vt] paraview --script=workflow/scripts/paraview_disks.py

RUN.xdmf is a sidecar of workflow/scripts/xdmf.py (.xdmf: the Xdmf3 reader; .xdmf2: the XDMF 2
reader). The disks are points drawn as "Point Gaussian" circles whose radius is the `radius`
array; v_t/(omega R) and the spin s = -omega_z d_small / (2 omega R) are Calculator filters over
the file's arrays, normalised by the numbers in the sidecar's <Information Name="shearcell">.
--time is in seconds after the start of shear (default: the first snapshot).
"""
import argparse
import json
import os
import re
import sys

from paraview import simple as pv

FIELDS = {
    "vt": ("v_t / (omega R)", [0.0, 1.0]),
    "spin": ("spin s", [-1.0, 1.0]),
    "species": ("species", [0.0, 1.0]),
    "angular_velocity": ("omega_z (s-1)", None),
}


def sidecar_meta(path):
    with open(path, encoding="utf-8") as fh:
        head = fh.read(4096)
    m = re.search(r"<Information Name=\"shearcell\" Value='([^']*)'", head)
    if not m:
        raise SystemExit(f"paraview_disks: {path} has no <Information Name=\"shearcell\"> (not a shearcell sidecar?)")
    return json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&"))


def show(path, field="vt", time=None, screenshot=None, size=(1000, 800)):
    path = os.path.abspath(path)        # Xdmf3 resolves run.h5 against the sidecar's directory
    meta = sidecar_meta(path)
    if path.endswith(".xdmf2"):
        reader = pv.XDMFReader(registrationName=os.path.basename(path), FileNames=[path])
    else:
        reader = pv.Xdmf3ReaderS(registrationName=os.path.basename(path), FileName=[path])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues)
    source = reader
    ws, d = meta["wall_speed"], meta["d_small"]
    if field == "vt":
        source = pv.Calculator(registrationName="v_t", Input=reader, ResultArrayName="vt")
        source.Function = f"(coordsX*velocity_Y-coordsY*velocity_X)/sqrt(coordsX^2+coordsY^2)/({ws!r})"
    elif field == "spin":
        source = pv.Calculator(registrationName="spin", Input=reader, ResultArrayName="spin")
        source.Function = f"-angular_velocity*{d!r}/(2*{ws!r})"
    view = pv.GetActiveViewOrCreate("RenderView")
    disks = pv.Show(source, view)
    disks.SetRepresentationType("Point Gaussian")
    disks.ShaderPreset = "Plain circle"
    disks.ScaleByArray = 1
    disks.SetScaleArray = ["POINTS", "radius"]
    disks.UseScaleFunction = 0          # radius = GaussianRadius x the radius array, in metres
    disks.GaussianRadius = 1.0
    pv.ColorBy(disks, ("POINTS", field))
    lut = pv.GetColorTransferFunction(field)
    lut.ApplyPreset("Viridis (matplotlib)" if field == "vt" else "Cool to Warm", True)
    label, rng = FIELDS[field]
    if rng:
        lut.RescaleTransferFunction(*rng)
    disks.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = label
    bar.ComponentTitle = ""
    bar.WindowLocation = "Any Location"
    bar.Position = [0.78, 0.25]
    bar.ScalarBarLength = 0.5
    bar.TitleFontSize = bar.LabelFontSize = 14
    bar.RangeLabelFormat = "%-#.2g"
    # the wheel and the outer ring (their bumps are not in the sidecar)
    for name, inner, outer in (("wheel", 0.0, meta["r_in"]), ("outer ring", meta["r_out"], 1.03 * meta["r_out"])):
        ring = pv.Disk(registrationName=name, InnerRadius=inner, OuterRadius=outer, CircumferentialResolution=256)
        rd = pv.Show(ring, view)
        rd.AmbientColor = rd.DiffuseColor = [0.75, 0.75, 0.75]
    clock = pv.AnnotateTimeFilter(registrationName="time after shear start", Input=reader)
    clock.Format = "t = {time:.2f} s after shear start"
    clock.Shift = -meta["measured_start"]
    label_display = pv.Show(clock, view)
    label_display.FontSize = 14
    label_display.WindowLocation = "Upper Left Corner"
    view.InteractionMode = "2D"
    view.OrientationAxesVisibility = 0
    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    t = times[0] if time is None else min(times, key=lambda x: abs(x - (time + meta["measured_start"])))
    scene.AnimationTime = t
    view.ViewTime = t
    pv.SetActiveSource(reader)
    view.ResetCamera()
    pv.Render(view)
    if screenshot:
        pv.SaveScreenshot(screenshot, view, ImageResolution=list(size), TransparentBackground=0)
    return reader, times


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("xdmf")
    p.add_argument("--field", choices=sorted(FIELDS), default="vt")
    p.add_argument("--time", type=float)
    p.add_argument("--screenshot")
    p.add_argument("--size", type=int, nargs=2, default=[1000, 800])
    a = p.parse_args(argv)
    reader, times = show(a.xdmf, a.field, a.time, a.screenshot, tuple(a.size))
    info = reader.GetDataInformation()
    print(f"paraview_disks: {a.xdmf}: {info.GetNumberOfPoints()} disks, {len(times)} time steps"
          + (f", screenshot {a.screenshot}" if a.screenshot else ""))


if os.environ.get("SHEARCELL_XDMF"):       # paraview --script=... (the GUI passes no arguments)
    show(os.environ["SHEARCELL_XDMF"], os.environ.get("SHEARCELL_FIELD", "vt"),
         float(os.environ["SHEARCELL_TIME"]) if os.environ.get("SHEARCELL_TIME") else None)
elif __name__ == "__main__":
    main(sys.argv[1:])
