"""Measures a rendered PNG with VTK alone (vtkPNGReader + numpy, both in pvpython/pvbatch): its
size, the fraction of pixels that differ from the background, and the fractions of clearly red
(the seed, or the high end of ParaView's default colour map), clearly green (the DIGs) and
clearly blue (the low end of the colour map) pixels. Used by MakeFigures.py, TestGUIScreenshot.py
and TestGUIPlayer.py (which also writes its pictures with write_rgb); also a command-line check:

    pvpython dig_image_check.py [--size WxH] [--min-red F] [--min-green F] [--min-foreground F]
        image.png...
"""
import argparse
import os
import sys

import numpy
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonDataModel import vtkImageData
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter


def read_rgb(path):
    """(height x width x 3) uint8 array, row 0 at the top; raises on an unreadable file."""
    if not os.path.isfile(path):
        raise IOError("no such image: %s" % path)
    reader = vtkPNGReader()
    if not reader.CanReadFile(path):
        raise IOError("not a PNG file: %s" % path)
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars is None or width * height == 0:
        raise IOError("empty image: %s" % path)
    pixels = numpy_support.vtk_to_numpy(scalars).reshape(height, width, -1)
    if pixels.shape[2] == 1 or pixels.shape[2] == 2:  # grey (+ alpha)
        pixels = numpy.repeat(pixels[:, :, :1], 3, axis=2)
    return pixels[::-1, :, :3].astype(numpy.int32)


def write_rgb(rgb, path):
    """Writes a (height x width x 3) uint8 array, row 0 at the top, as a PNG (compressed hard:
    pictures of windows go into the documentation)."""
    height, width, _ = rgb.shape
    image = vtkImageData()
    image.SetDimensions(width, height, 1)
    scalars = numpy_support.numpy_to_vtk(
        numpy.ascontiguousarray(rgb[::-1].reshape(-1, 3), dtype=numpy.uint8), deep=1)
    scalars.SetName("RGB")
    image.GetPointData().SetScalars(scalars)
    writer = vtkPNGWriter()
    writer.SetCompressionLevel(9)
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def fraction_near(rgb, colour, tolerance=12):
    """The fraction of pixels within `tolerance` (per channel) of an (r, g, b) colour."""
    difference = numpy.abs(rgb - numpy.array(colour, dtype=numpy.int32)).max(axis=2)
    return (difference <= tolerance).sum() / float(rgb.shape[0] * rgb.shape[1])


def measure(path, background=None):
    """Size and colour fractions of a PNG. background: an (r, g, b) or None for the colour of
    the image's corners (the most frequent of the four)."""
    rgb = read_rgb(path)
    height, width, _ = rgb.shape
    if background is None:
        corners = [tuple(rgb[y, x]) for y in (0, height - 1) for x in (0, width - 1)]
        background = max(set(corners), key=corners.count)
    r, g, b = rgb[:, :, 0], rgb[:, :, 1], rgb[:, :, 2]
    red = (r >= 140) & (g <= 0.45 * r) & (b <= 0.45 * r)
    green = (g >= 90) & (r <= 0.6 * g) & (b <= 0.6 * g)
    blue = (b >= 140) & (r <= 0.6 * b) & (g <= 0.75 * b)
    magenta = (r >= 120) & (b >= 0.45 * r) & (g <= 0.45 * r)   # handle loops
    total = float(width * height)
    return {
        "path": path,
        "width": width,
        "height": height,
        "background": tuple(int(c) for c in background),
        "foreground": 1.0 - fraction_near(rgb, background),
        "red": red.sum() / total,
        "green": green.sum() / total,
        "magenta": magenta.sum() / total,
        "blue": blue.sum() / total,
        "distinct_colours": len(numpy.unique(rgb.reshape(-1, 3)[::7], axis=0)),
        "bytes": os.path.getsize(path),
    }


def describe(m):
    return ("%s: %dx%d, %d bytes, background %s, foreground %.1f%%, red %.2f%%, green %.2f%%, "
            "magenta %.2f%%, blue %.2f%%, %d colours (sampled)"
            % (os.path.basename(m["path"]), m["width"], m["height"], m["bytes"], m["background"],
               100 * m["foreground"], 100 * m["red"], 100 * m["green"], 100 * m["magenta"],
               100 * m["blue"], m["distinct_colours"]))


def failures(m, size=None, min_red=0.0, min_green=0.0, min_foreground=0.0, max_foreground=0.995,
             min_magenta=0.0, min_blue=0.0):
    """The reasons the measured image is not the picture expected (empty list: it is)."""
    problems = []
    if size is not None and (m["width"], m["height"]) != tuple(size):
        problems.append("size %dx%d, expected %dx%d" % (m["width"], m["height"], size[0], size[1]))
    if m["foreground"] < min_foreground:
        problems.append("only %.2f%% of the pixels differ from the background (need %.2f%%)"
                        % (100 * m["foreground"], 100 * min_foreground))
    if m["foreground"] > max_foreground:
        problems.append("%.2f%% of the pixels differ from the corner colour: no background"
                        % (100 * m["foreground"]))
    if m["red"] < min_red:
        problems.append("red (seed) pixels %.3f%% < %.3f%%" % (100 * m["red"], 100 * min_red))
    if m["green"] < min_green:
        problems.append("green (DIG) pixels %.3f%% < %.3f%%" % (100 * m["green"], 100 * min_green))
    if m["magenta"] < min_magenta:
        problems.append("magenta (handle loop) pixels %.3f%% < %.3f%%"
                        % (100 * m["magenta"], 100 * min_magenta))
    if m["blue"] < min_blue:
        problems.append("blue (handle pair) pixels %.3f%% < %.3f%%"
                        % (100 * m["blue"], 100 * min_blue))
    if m["distinct_colours"] < 8:
        problems.append("only %d distinct colours: not a shaded rendering" % m["distinct_colours"])
    return problems


def check(path, **limits):
    """Measures, prints and checks one image; returns True when it passes."""
    try:
        m = measure(path)
    except IOError as error:
        print("FAIL:", error)
        return False
    print(describe(m))
    problems = failures(m, **limits)
    for problem in problems:
        print("FAIL: %s: %s" % (os.path.basename(path), problem))
    if not problems:
        print("ok: %s is a picture with the seed (red) and DIGs (green)" % os.path.basename(path))
    return not problems


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("images", nargs="+")
    parser.add_argument("--size", help="WIDTHxHEIGHT expected")
    parser.add_argument("--min-red", type=float, default=0.0005)
    parser.add_argument("--min-green", type=float, default=0.005)
    parser.add_argument("--min-foreground", type=float, default=0.10)
    args = parser.parse_args(argv)
    size = tuple(int(v) for v in args.size.lower().split("x")) if args.size else None
    ok = True
    for path in args.images:
        ok &= check(path, size=size, min_red=args.min_red, min_green=args.min_green,
                    min_foreground=args.min_foreground)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
