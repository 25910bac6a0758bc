// SPDX-License-Identifier: BSD-3-Clause
#include "digTestVolumes.h"

#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>

namespace digtest
{

LabelVolume::LabelVolume(int nx, int ny, int nz)
  : Dimensions{ { nx, ny, nz } }
  , Values(std::size_t(nx) * std::size_t(ny) * std::size_t(nz), 0)
{
}

bool LabelVolume::Inside(int x, int y, int z) const
{
  return x >= 0 && y >= 0 && z >= 0 && x < this->Dimensions[0] && y < this->Dimensions[1] &&
    z < this->Dimensions[2];
}

std::uint8_t LabelVolume::Get(int x, int y, int z) const
{
  return this->Inside(x, y, z)
    ? this->Values[(std::size_t(z) * this->Dimensions[1] + y) * this->Dimensions[0] + x]
    : 0;
}

void LabelVolume::Set(int x, int y, int z, std::uint8_t label)
{
  if (this->Inside(x, y, z))
  {
    this->Values[(std::size_t(z) * this->Dimensions[1] + y) * this->Dimensions[0] + x] = label;
  }
}

void LabelVolume::Paint(
  const std::function<bool(double, double, double)>& inside, std::uint8_t label)
{
  for (int z = 0; z < this->Dimensions[2]; ++z)
  {
    for (int y = 0; y < this->Dimensions[1]; ++y)
    {
      for (int x = 0; x < this->Dimensions[0]; ++x)
      {
        if (inside(x, y, z))
        {
          this->Set(x, y, z, label);
        }
      }
    }
  }
}

std::vector<LatticePoint> LabelVolume::Points(std::uint8_t label) const
{
  std::vector<LatticePoint> points;
  for (int z = 0; z < this->Dimensions[2]; ++z)
  {
    for (int y = 0; y < this->Dimensions[1]; ++y)
    {
      for (int x = 0; x < this->Dimensions[0]; ++x)
      {
        if (this->Get(x, y, z) == label)
        {
          points.push_back({ x, y, z });
        }
      }
    }
  }
  return points;
}

namespace
{
double Square(double v)
{
  return v * v;
}
} // namespace

LabelVolume SolidTorus(double R, double r)
{
  const int n = int(std::ceil(2 * (R + r))) + 5;
  const int nz = int(std::ceil(2 * r)) + 5;
  LabelVolume volume(n, n, nz);
  const double c = 0.5 * (n - 1), cz = 0.5 * (nz - 1);
  volume.Paint(
    [&](double x, double y, double z) {
      return Square(std::hypot(x - c, y - c) - R) + Square(z - cz) <= r * r;
    },
    1);
  return volume;
}

LabelVolume Genus3Plate()
{
  LabelVolume volume(46, 18, 10);
  volume.Paint(
    [](double x, double y, double z) {
      const bool plate = x >= 2 && x <= 43 && y >= 2 && y <= 15 && z >= 2 && z <= 7;
      bool hole = false;
      for (double hx : { 9.0, 22.5, 36.0 })
      {
        hole = hole || Square(x - hx) + Square(y - 8.5) <= 3.2 * 3.2;
      }
      return plate && !hole;
    },
    1);
  return volume;
}

LabelVolume BallWithCavity(double R, double rInner)
{
  const int n = int(std::ceil(2 * R)) + 5;
  LabelVolume volume(n, n, n);
  const double c = 0.5 * (n - 1);
  volume.Paint(
    [&](double x, double y, double z) {
      const double d2 = Square(x - c) + Square(y - c) + Square(z - c);
      return d2 <= R * R && d2 > rInner * rInner;
    },
    1);
  return volume;
}

LabelVolume TwoBalls(double r, const std::array<int, 3>& offset)
{
  const int margin = 3;
  const int reach = int(std::ceil(r));
  std::array<int, 3> dims;
  std::array<int, 3> first;
  for (int a = 0; a < 3; ++a)
  {
    const int lo = std::min(0, offset[a]) - reach - margin;
    const int hi = std::max(0, offset[a]) + reach + margin;
    dims[a] = hi - lo + 1;
    first[a] = -lo;
  }
  LabelVolume volume(dims[0], dims[1], dims[2]);
  volume.Paint(
    [&](double x, double y, double z) {
      const double px = x - first[0], py = y - first[1], pz = z - first[2];
      return Square(px) + Square(py) + Square(pz) <= r * r ||
        Square(px - offset[0]) + Square(py - offset[1]) + Square(pz - offset[2]) <= r * r;
    },
    1);
  return volume;
}

LabelVolume Sheet(int side)
{
  LabelVolume volume(side + 4, side + 4, 5);
  volume.Paint([&](double x, double y,
                 double z) { return x >= 2 && y >= 2 && x < side + 2 && y < side + 2 && z == 2; },
    1);
  return volume;
}

LabelVolume BoxWithThinHandle()
{
  LabelVolume volume(24, 14, 14);
  volume.Paint([](double x, double y,
                 double z) { return x >= 2 && x <= 21 && y >= 2 && y <= 11 && z >= 2 && z <= 7; },
    1);
  // A rod of face-adjacent voxels from the top face (z = 7) up, across and down again.
  for (int z = 8; z <= 11; ++z)
  {
    volume.Set(6, 6, z, 1);
    volume.Set(17, 6, z, 1);
  }
  for (int x = 6; x <= 17; ++x)
  {
    volume.Set(x, 6, 11, 1);
  }
  return volume;
}

vtkSmartPointer<vtkImageData> MakeLabelsVolume()
{
  // World geometry in millimetres; samples at the points of a 96 x 64 x 32 grid.
  const std::array<int, 3> dims = { { 96, 64, 32 } };
  const std::array<double, 3> spacing = { { 0.62, 0.62, 1.33 } };
  const std::array<double, 3> origin = { { -29.45, -19.53, -20.17 } };
  LabelVolume volume(dims[0], dims[1], dims[2]);
  auto world = [&](double x, double y, double z) {
    return std::array<double, 3>{ { origin[0] + spacing[0] * x, origin[1] + spacing[1] * y,
      origin[2] + spacing[2] * z } };
  };
  // Label 1: two solid tori (major radius 7, minor 3) in the plane z = 8 whose rings overlap
  // in one region: a genus-2 handlebody.
  volume.Paint(
    [&](double x, double y, double z) {
      const auto p = world(x, y, z);
      auto torus = [&](double cx) {
        return Square(std::hypot(p[0] - cx, p[1]) - 7.0) + Square(p[2] - 8.0) <= 9.0;
      };
      return torus(-6.0) || torus(6.0);
    },
    1);
  // Label 2: a ball of radius 8 with a cavity of radius 4.
  volume.Paint(
    [&](double x, double y, double z) {
      const auto p = world(x, y, z);
      const double d2 = Square(p[0] + 16.0) + Square(p[1]) + Square(p[2] + 10.0);
      return d2 <= 64.0 && d2 > 16.0;
    },
    2);
  // Label 3: a ball of radius 6 with a handle one voxel thick (a segmentation defect): a rod
  // of face-adjacent voxels in the layer through the ball's centre, out and back.
  volume.Paint(
    [&](double x, double y, double z) {
      const auto p = world(x, y, z);
      return Square(p[0] - 14.0) + Square(p[1]) + Square(p[2] + 10.0) <= 36.0;
    },
    3);
  const int layer = int(std::lround((-10.0 - origin[2]) / spacing[2]));
  const int x0 = int(std::lround((17.0 - origin[0]) / spacing[0]));
  const int x1 = int(std::lround((25.0 - origin[0]) / spacing[0]));
  const int y0 = int(std::lround((-3.0 - origin[1]) / spacing[1]));
  const int y1 = int(std::lround((3.0 - origin[1]) / spacing[1]));
  for (int x = x0; x <= x1; ++x)
  {
    volume.Set(x, y0, layer, 3);
    volume.Set(x, y1, layer, 3);
  }
  for (int y = y0; y <= y1; ++y)
  {
    volume.Set(x1, y, layer, 3);
  }
  return ToImage(volume, spacing, origin, false, "Labels");
}

vtkSmartPointer<vtkImageData> ToImage(const LabelVolume& volume,
  const std::array<double, 3>& spacing, const std::array<double, 3>& origin, bool cellData,
  const char* name)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  const int extra = cellData ? 1 : 0;
  image->SetDimensions(
    volume.Dimensions[0] + extra, volume.Dimensions[1] + extra, volume.Dimensions[2] + extra);
  image->SetSpacing(spacing.data());
  image->SetOrigin(origin.data());
  vtkNew<vtkUnsignedCharArray> values;
  values->SetName(name);
  values->SetNumberOfValues(vtkIdType(volume.Values.size()));
  std::copy(volume.Values.begin(), volume.Values.end(), values->GetPointer(0));
  vtkDataSetAttributes* attributes =
    cellData ? static_cast<vtkDataSetAttributes*>(image->GetCellData()) : image->GetPointData();
  attributes->SetScalars(values);
  return image;
}

std::vector<LatticePoint> BruteForceSurface(const std::vector<LatticePoint>& object)
{
  const std::set<LatticePoint> inside(object.begin(), object.end());
  std::vector<LatticePoint> surface;
  const int steps[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 },
    { 0, 0, -1 } };
  for (const LatticePoint& p : inside)
  {
    for (const auto& s : steps)
    {
      if (!inside.count({ p[0] + s[0], p[1] + s[1], p[2] + s[2] }))
      {
        surface.push_back(p);
        break;
      }
    }
  }
  return surface;
}

std::size_t BruteForceThinVoxels(const std::vector<LatticePoint>& object)
{
  const std::set<LatticePoint> inside(object.begin(), object.end());
  const std::vector<LatticePoint> surface = BruteForceSurface(object);
  const std::set<LatticePoint> boundary(surface.begin(), surface.end());
  auto interior = [&](const LatticePoint& p) { return inside.count(p) && !boundary.count(p); };
  std::size_t thin = 0;
  for (const LatticePoint& p : surface)
  {
    bool nearInterior = false;
    for (int dz = -1; dz <= 1 && !nearInterior; ++dz)
    {
      for (int dy = -1; dy <= 1 && !nearInterior; ++dy)
      {
        for (int dx = -1; dx <= 1 && !nearInterior; ++dx)
        {
          nearInterior = interior({ p[0] + dx, p[1] + dy, p[2] + dz });
        }
      }
    }
    thin += nearInterior ? 0 : 1;
  }
  return thin;
}

std::size_t BruteForceCriticalConfigurations(const std::vector<LatticePoint>& object)
{
  const std::set<LatticePoint> inside(object.begin(), object.end());
  if (object.empty())
  {
    return 0;
  }
  LatticePoint lo = object[0], hi = object[0];
  for (const LatticePoint& p : object)
  {
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = std::min(lo[a], p[a] - 1);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  std::size_t critical = 0;
  for (int z = lo[2]; z <= hi[2]; ++z)
  {
    for (int y = lo[1]; y <= hi[1]; ++y)
    {
      for (int x = lo[0]; x <= hi[0]; ++x)
      {
        bool block[2][2][2];
        int count = 0;
        for (int k = 0; k < 8; ++k)
        {
          block[k & 1][(k >> 1) & 1][k >> 2] =
            inside.count({ x + (k & 1), y + ((k >> 1) & 1), z + (k >> 2) }) > 0;
          count += block[k & 1][(k >> 1) & 1][k >> 2];
        }
        // The three 2 x 2 squares through the block's lowest corner's axes pairs, once per
        // square: the squares of this block with the lowest coordinate on the third axis.
        auto diagonal = [](bool a, bool b, bool c, bool d) { return a == d && b == c && a != b; };
        critical += diagonal(block[0][0][0], block[1][0][0], block[0][1][0], block[1][1][0]);
        critical += diagonal(block[0][0][0], block[1][0][0], block[0][0][1], block[1][0][1]);
        critical += diagonal(block[0][0][0], block[0][1][0], block[0][0][1], block[0][1][1]);
        // Two opposite corners alone (of either kind).
        if (count == 2 || count == 6)
        {
          const bool kind = count == 2;
          for (int k = 0; k < 4; ++k)
          {
            const int a = k, b = 7 - k;
            if (block[a & 1][(a >> 1) & 1][a >> 2] == kind &&
              block[b & 1][(b >> 1) & 1][b >> 2] == kind)
            {
              ++critical;
            }
          }
        }
      }
    }
  }
  return critical;
}

std::string StoredGzip(const std::string& bytes)
{
  auto little = [](std::uint32_t value, int count) {
    std::string out;
    for (int i = 0; i < count; ++i)
    {
      out += char((value >> (8 * i)) & 0xFFu);
    }
    return out;
  };
  // ID1 ID2, deflate, no flags, no time, no extra flags, unknown OS.
  std::string member("\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\xff", 10);
  std::size_t at = 0;
  do
  {
    const std::size_t length = std::min<std::size_t>(65535, bytes.size() - at);
    const bool last = at + length == bytes.size();
    member += char(last ? 1 : 0); // BFINAL, BTYPE 00: stored
    member += little(std::uint32_t(length), 2) + little(std::uint32_t(~length & 0xFFFFu), 2);
    member.append(bytes, at, length);
    at += length;
  } while (at < bytes.size());
  const auto crc =
    std::uint32_t(crc32(0L, reinterpret_cast<const Bytef*>(bytes.data()), uInt(bytes.size())));
  return member + little(crc, 4) + little(std::uint32_t(bytes.size()), 4);
}

} // namespace digtest
