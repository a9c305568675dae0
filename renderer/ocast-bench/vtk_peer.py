#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# The peer of ocast-bench's frame-time comparison: VTK's GPU ray caster
# (vtkGPUVolumeRayCastMapper, Debian python3-vtk9) on the scene's cells as a uniform box,
# timed in the same run on the same GL driver. ocast-bench writes the job (JSON: the raw float32
# volume, its spacing in km, the colour and opacity tables, the camera) and reads this script's
# one-line JSON answer from stdout:
#   {"gl": ..., "frame_ms": median, "frame_ms_all": [...], "covered_pixels": n,
#    "samples_per_ray": mean ray-box chord / sample distance over covered pixels (an upper
#    bound: VTK may stop a ray early), "chord_pixels": pixels whose ray meets the box,
#    "accuracy": [{"factor", "frame_ms", "samples_per_ray", "png"}, ...], "converged_png"}
# The job's optional "accuracy" ({"factors": [...], "converged": f, "frames": n}) draws the same
# view again at those multiples of the sample distance (median of n frames each) and once at
# the converged multiple: ocast-bench measures each image against the converged one.
# Usage: vtk_peer.py JOB.json  (needs an X display: ocast-bench runs it under xvfb-run)
import json
import statistics
import sys
import time

import numpy as np
import vtk
from vtk.util import numpy_support


def fail(message):
    print(f"vtk_peer.py: {message}", file=sys.stderr)
    sys.exit(1)


def volume_of(job):
    nx, ny, nz = job["dims"]
    raw = np.fromfile(job["raw"], dtype="<f4")
    if raw.size != nx * ny * nz:
        fail(f"{job['raw']}: {raw.size} values, expected {nx * ny * nz}")
    image = vtk.vtkImageData()
    image.SetDimensions(nx, ny, nz)
    image.SetSpacing(*job["spacing_km"])
    image.SetOrigin(0.0, 0.0, 0.0)
    array = numpy_support.numpy_to_vtk(raw, deep=True, array_type=vtk.VTK_FLOAT)
    image.GetPointData().SetScalars(array)
    return image


def property_of(job):
    lo, hi = job["range"]
    colors = vtk.vtkColorTransferFunction()
    for i, rgb in enumerate(job["colors"]):
        colors.AddRGBPoint(lo + (hi - lo) * i / (len(job["colors"]) - 1), *[c / 255.0 for c in rgb])
    opacity = vtk.vtkPiecewiseFunction()
    eps = 1e-6 * (hi - lo)
    opacity.AddPoint(lo - 1.0, 0.0)
    for a, b, alpha in job["intervals"]:
        opacity.AddPoint(lo + (hi - lo) * a, alpha)
        opacity.AddPoint(lo + (hi - lo) * b - eps, alpha)
    opacity.AddPoint(hi + 1.0, 0.0)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(colors)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(job["opacity_unit_km"])
    prop.SetInterpolationTypeToLinear()
    prop.ShadeOff()
    return prop


def chords(camera, box, width, height):
    """Length of each pixel's ray inside the axis-aligned box (0 where it misses)."""
    eye = np.array(camera.GetPosition())
    focal = np.array(camera.GetFocalPoint())
    up = np.array(camera.GetViewUp())
    forward = focal - eye
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    tan_y = np.tan(np.radians(camera.GetViewAngle()) / 2)
    tan_x = tan_y * width / height
    px = (np.arange(width) + 0.5) / width * 2 - 1
    py = (np.arange(height) + 0.5) / height * 2 - 1
    gx, gy = np.meshgrid(px, py)
    d = forward + gx[..., None] * tan_x * right + gy[..., None] * tan_y * up
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    lo, hi = np.zeros(3), np.array(box)
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = (lo - eye) / d
        t1 = (hi - eye) / d
    tmin = np.nanmax(np.minimum(t0, t1), axis=-1)
    tmax = np.nanmin(np.maximum(t0, t1), axis=-1)
    return np.clip(tmax - np.maximum(tmin, 0.0), 0.0, None)


def main():
    if len(sys.argv) != 2:
        fail("usage: vtk_peer.py JOB.json")
    job = json.load(open(sys.argv[1]))
    width, height = job["width"], job["height"]
    image = volume_of(job)
    mapper = vtk.vtkGPUVolumeRayCastMapper()
    mapper.SetInputData(image)
    mapper.AutoAdjustSampleDistancesOff()
    mapper.SetSampleDistance(job["sample_distance_km"])
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(property_of(job))
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(*[c for c in job["background"]])
    renderer.AddVolume(volume)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.AddRenderer(renderer)
    box = [(n - 1) * s for n, s in zip(job["dims"], job["spacing_km"])]
    cam = renderer.GetActiveCamera()
    centre = [b / 2 for b in box]
    cam.SetFocalPoint(*centre)
    c = job["camera"]
    pitch, heading, dist = np.radians(c["pitch_deg"]), np.radians(c["heading_deg"]), c["distance_km"]
    # Pitch from the vertical, heading clockwise from north (+y), looking down -z at pitch 0.
    offset = dist * np.array([-np.sin(pitch) * np.sin(heading), -np.sin(pitch) * np.cos(heading), np.cos(pitch)])
    cam.SetPosition(*(np.array(centre) + offset))
    cam.SetViewUp(np.sin(heading), np.cos(heading), 0.0)
    cam.SetViewAngle(c["view_angle_deg"])
    renderer.ResetCameraClippingRange()
    background = np.round(np.array(job["background"]) * 255).astype(int)

    def render(distance, frames, png, count=False):
        """Frame times (ms) at this sample distance after one untimed frame; writes png; with
        count, also the pixels that differ from the background (else None)."""
        mapper.SetSampleDistance(distance)
        window.Render()  # upload and shader compilation, or the new distance's first frame
        times = []
        for _ in range(frames):
            cam.Modified()
            t = time.perf_counter()
            window.Render()
            window.WaitForCompletion()
            times.append(1e3 * (time.perf_counter() - t))
        grab = vtk.vtkWindowToImageFilter()
        grab.SetInput(window)
        grab.SetInputBufferTypeToRGB()
        grab.ReadFrontBufferOff()
        grab.Update()
        if png:
            writer = vtk.vtkPNGWriter()
            writer.SetFileName(png)
            writer.SetInputConnection(grab.GetOutputPort())
            writer.Write()
        if not count:
            return times, None
        pixels = numpy_support.vtk_to_numpy(grab.GetOutput().GetPointData().GetScalars()).reshape(height, width, 3)
        return times, int(np.any(np.abs(pixels.astype(int) - background) > 0, axis=-1).sum())

    distance = job["sample_distance_km"]
    times, covered = render(distance, job["frames"], job.get("png"), count=True)
    chord = chords(cam, box, width, height)
    hit = chord > 0
    mean_chord = float(chord[hit].mean()) if hit.any() else 0.0
    answer = {"frame_ms": statistics.median(times), "frame_ms_all": times, "covered_pixels": covered,
              "chord_pixels": int(hit.sum()), "samples_per_ray": mean_chord / distance}
    sweep = job.get("accuracy")
    if sweep:
        answer["accuracy"] = []
        for f in sweep["factors"]:
            png = f"{job['png'][:-4]}-x{f:g}.png"
            t, _ = render(distance * f, sweep["frames"], png)
            answer["accuracy"].append({"factor": f, "frame_ms": statistics.median(t), "samples_per_ray": mean_chord / (distance * f),
                                       "png": png})
        answer["converged_png"] = f"{job['png'][:-4]}-converged.png"
        render(distance * sweep["converged"], 0, answer["converged_png"])
    gl = window.ReportCapabilities()
    renderer_line = next((l.split(":", 1)[1].strip() for l in gl.splitlines() if l.startswith("OpenGL renderer string")), "unknown")
    answer.update({"gl": renderer_line, "vtk": vtk.vtkVersion.GetVTKVersion()})
    print(json.dumps(answer))


if __name__ == "__main__":
    main()
