"""pvpython: ObjectSurface on the shipped label volume (Data/labels.vti: CT-like spacing
0.62 x 0.62 x 1.33 mm, three labels), then GeodesicBFS and DIGExtract on its surface voxels,
as a user would script it; also an example of the filter's pvpython API.

- label 1 (two fused solid tori): the surface is one closed shell, IsSeparating 1, Genus 2 =
  SolidB1, and DIGExtract reads genus 2 from the DIGs (Agrees 1);
- label 2 (a ball with a cavity): two shells, SolidB2 1 (one cavity), genus 0;
- label 3 (a ball with a handle one voxel thick): SolidB1 1, but the surface voxels are no
  separating shell there: IsSeparating 0, Genus -1 and a note;
- the volume was resampled to 0.62 isotropic (nearest neighbor for labels), as Resampling says.
"""
import dig_test_support as support
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403

support.load()
volume = OpenDataFile(support.data("labels.vti"))


def table_values(proxy, port):
    proxy.UpdatePipeline()
    table = servermanager.Fetch(proxy, idx=port)
    return {table.GetColumnName(c): table.GetValue(0, c).ToString()
            for c in range(table.GetNumberOfColumns())}


surface = ObjectSurface(Input=volume, Scalars=["POINTS", "Labels"],
                        SelectionMode="Label", LabelValue=1, OutputType="Voxel list")
distance = GeodesicBFS(Input=surface)
digs = DIGExtract(Input=distance, Tau=3)

solid = table_values(surface, 1)
print("ObjectSurface, label 1:", solid)
support.check(solid["SolidB0"] == "1" and solid["SolidB1"] == "2" and solid["SolidB2"] == "0",
              "label 1 is one solid with two tunnels and no cavity")
support.check(solid["IsSeparating"] == "1" and solid["Genus"] == "2",
              "its surface voxels are a separating shell of genus 2")
support.check(int(solid["EulerCharacteristic"]) == 2 * int(solid["SolidEulerCharacteristic"]),
              "chi(surface) = 2 chi(solid)")
support.check("resampled 96 x 64 x 32" in solid["Resampling"] and "nearest" in solid["Resampling"],
              "the anisotropic volume was resampled by nearest neighbor")
read = table_values(digs, 2)
print("DIGExtract on it:", read)
support.check(read["Genus"] == "2" and read["Agrees"] == "1", "DIGExtract reads genus 2 from the DIGs")

surface.LabelValue = 2
cavity = table_values(surface, 1)
support.check(cavity["SolidB2"] == "1" and cavity["B0"] == "2" and cavity["Genus"] == "0",
              "label 2: one cavity, two shells, genus 0")

surface.LabelValue = 3
handle = table_values(surface, 1)
print("label 3:", handle)
support.check(handle["SolidB1"] == "1" and handle["IsSeparating"] == "0" and handle["Genus"] == "-1"
              and "genus unknown" in handle["GenusNote"],
              "label 3: the one-voxel handle is a tunnel of the solid; the surface's genus is unknown")

# The voxel set on the suite's lattice: spacing 0.62 = 1 / ScaleFactor.
surface.OutputType = "Image"
image = support.fetch(surface)
support.check(abs(support.field(image, "ScaleFactor") - 1 / 0.62) < 1e-9 and
              abs(image.GetSpacing()[2] - 0.62) < 1e-12, "the voxel image has spacing 0.62")

# Scalars left as pvpython leaves it when the reader has not run yet ([None, '']): the active
# scalars, as the filter's default (it used to fail: "no array to read").
fresh = XMLImageDataReader(FileName=[support.data("labels.vti")])
unnamed = ObjectSurface(Input=fresh, SelectionMode="Label", LabelValue=1, OutputType="Voxel list")
print("Scalars of a filter on a reader that has not run:", unnamed.Scalars)
active = table_values(unnamed, 1)
support.check(active["Genus"] == "2" and active["SolidB0"] == "1",
              "with no array named, the active scalars (Labels) are read: label 1, genus 2")

# A threshold range inside the labels (0 .. 3): blending 0 with 2 or 3 passes through [0.5, 1.5],
# so the selection is interpolated, not the values; label 1 alone, no false shells around 2, 3.
band = ObjectSurface(Input=volume, Scalars=["POINTS", "Labels"], SelectionMode="Threshold",
                     LowerThreshold=0.5, UpperThreshold=1.5, OutputType="Voxel list")
ranged = table_values(band, 1)
print("threshold [0.5, 1.5]:", ranged)
support.check(ranged["SolidB0"] == "1" and ranged["SolidB1"] == "2" and ranged["SolidB2"] == "0"
              and ranged["Genus"] == "2", "the range [0.5, 1.5] is label 1: one solid of genus 2")
support.check("interpolation of the selection" in ranged["Resampling"],
              "Resampling says the selection was interpolated")
