// SPDX-License-Identifier: BSD-3-Clause
#include "digRegionLocator.h"

#include "digTriangleSoup.h"

#include <algorithm>
#include <cmath>

namespace dig
{
namespace
{

bool LexicographicallyLess(const Point3& a, const Point3& b)
{
  return a < b;
}

/// Sign of the edge function of the projected edge (p, q) (lexicographic order taken inside)
/// at the point (y, z) moved by (e, e^2); `direction` receives +1 when (p, q) was already in
/// that order, -1 otherwise. 0 only for an edge whose projection is a point.
int EdgeSign(const Point3& p, const Point3& q, double y, double z, int& direction)
{
  const bool ordered = LexicographicallyLess(p, q);
  const Point3& a = ordered ? p : q;
  const Point3& b = ordered ? q : p;
  direction = ordered ? 1 : -1;
  const double value = (b[1] - a[1]) * (z - a[2]) - (b[2] - a[2]) * (y - a[1]);
  if (value != 0.0)
  {
    return value > 0.0 ? 1 : -1;
  }
  // d/de of the value along (e, e^2): -(b_z - a_z) e + (b_y - a_y) e^2.
  if (b[2] != a[2])
  {
    return b[2] > a[2] ? -1 : 1;
  }
  return b[1] > a[1] ? 1 : (b[1] < a[1] ? -1 : 0);
}

} // namespace

RegionLocator::RegionLocator(
  const TriangleSoup& soup, const std::vector<std::int32_t>& shellOfTriangle)
  : Soup(soup)
  , ShellOfTriangle(shellOfTriangle)
{
  // A bin grid over the yz-projection, sized so that bins hold a few triangles each.
  double lo[2] = { 0, 0 }, hi[2] = { 0, 0 };
  bool first = true;
  std::size_t used = 0;
  for (std::size_t t = 0; t < soup.Size(); ++t)
  {
    if (shellOfTriangle[t] < 0)
    {
      continue;
    }
    ++used;
    for (std::int64_t id : soup.Triangles[t])
    {
      const Point3& p = soup.Points[std::size_t(id)];
      for (int a = 0; a < 2; ++a)
      {
        lo[a] = first ? p[a + 1] : std::min(lo[a], p[a + 1]);
        hi[a] = first ? p[a + 1] : std::max(hi[a], p[a + 1]);
      }
      first = false;
    }
  }
  const double extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  const double wanted = std::sqrt(double(std::max<std::size_t>(used, 1)));
  this->BinSize = std::max(extent / std::min(wanted, 4096.0), 1e-9);
  for (int a = 0; a < 2; ++a)
  {
    this->Origin[a] = lo[a];
    this->Bins[a] = std::int64_t((hi[a] - lo[a]) / this->BinSize) + 1;
  }
  auto binRange = [this](double a, double b, int axis) {
    const std::int64_t first = std::int64_t((std::min(a, b) - this->Origin[axis]) / this->BinSize);
    const std::int64_t last = std::int64_t((std::max(a, b) - this->Origin[axis]) / this->BinSize);
    return std::array<std::int64_t, 2>{ { std::max<std::int64_t>(0, first),
      std::min(this->Bins[axis] - 1, last) } };
  };
  // Counting sort of the triangles by bin (a triangle goes to every bin its box overlaps).
  this->BinStart.assign(std::size_t(this->Bins[0] * this->Bins[1] + 1), 0);
  for (int pass = 0; pass < 2; ++pass)
  {
    std::vector<std::uint32_t> next;
    if (pass == 1)
    {
      for (std::size_t b = 1; b < this->BinStart.size(); ++b)
      {
        this->BinStart[b] += this->BinStart[b - 1];
      }
      this->BinTriangles.resize(this->BinStart.back());
      next.assign(this->BinStart.begin(), this->BinStart.end() - 1);
    }
    for (std::size_t t = 0; t < soup.Size(); ++t)
    {
      if (shellOfTriangle[t] < 0)
      {
        continue;
      }
      const auto& ids = soup.Triangles[t];
      const Point3& a = soup.Points[std::size_t(ids[0])];
      const Point3& b = soup.Points[std::size_t(ids[1])];
      const Point3& c = soup.Points[std::size_t(ids[2])];
      const auto ry =
        binRange(std::min(a[1], std::min(b[1], c[1])), std::max(a[1], std::max(b[1], c[1])), 0);
      const auto rz =
        binRange(std::min(a[2], std::min(b[2], c[2])), std::max(a[2], std::max(b[2], c[2])), 1);
      for (std::int64_t by = ry[0]; by <= ry[1]; ++by)
      {
        for (std::int64_t bz = rz[0]; bz <= rz[1]; ++bz)
        {
          const std::size_t bin = std::size_t(by * this->Bins[1] + bz);
          if (pass == 0)
          {
            ++this->BinStart[bin + 1];
          }
          else
          {
            this->BinTriangles[next[bin]++] = std::uint32_t(t);
          }
        }
      }
    }
  }
}

std::vector<std::int32_t> RegionLocator::EnclosingShells(const Point3& p) const
{
  std::vector<std::int32_t> crossed;
  const std::int64_t by = std::int64_t(std::floor((p[1] - this->Origin[0]) / this->BinSize));
  const std::int64_t bz = std::int64_t(std::floor((p[2] - this->Origin[1]) / this->BinSize));
  if (by < 0 || bz < 0 || by >= this->Bins[0] || bz >= this->Bins[1])
  {
    return crossed;
  }
  const std::size_t bin = std::size_t(by * this->Bins[1] + bz);
  for (std::uint32_t k = this->BinStart[bin]; k < this->BinStart[bin + 1]; ++k)
  {
    const std::uint32_t t = this->BinTriangles[k];
    const auto& ids = this->Soup.Triangles[t];
    const Point3* v[3] = { &this->Soup.Points[std::size_t(ids[0])],
      &this->Soup.Points[std::size_t(ids[1])], &this->Soup.Points[std::size_t(ids[2])] };
    // Orientation of the projection, from edge (v0, v1) at v2, as the edge tests compute it.
    int direction;
    const int orientation = EdgeSign(*v[0], *v[1], (*v[2])[1], (*v[2])[2], direction) * direction;
    if (orientation == 0)
    {
      continue;
    }
    bool inside = true;
    for (int e = 0; e < 3 && inside; ++e)
    {
      const int sign = EdgeSign(*v[e], *v[(e + 1) % 3], p[1], p[2], direction) * direction;
      inside = sign == orientation;
    }
    if (!inside)
    {
      continue;
    }
    // The plane's x over (p_y, p_z), by the barycentric weights of the projection.
    const Point3& a = *v[0];
    const Point3& b = *v[1];
    const Point3& c = *v[2];
    const double area = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]);
    if (area == 0.0)
    {
      continue;
    }
    const double wb = ((p[1] - a[1]) * (c[2] - a[2]) - (p[2] - a[2]) * (c[1] - a[1])) / area;
    const double wc = ((b[1] - a[1]) * (p[2] - a[2]) - (b[2] - a[2]) * (p[1] - a[1])) / area;
    const double x = a[0] + wb * (b[0] - a[0]) + wc * (c[0] - a[0]);
    if (x > p[0])
    {
      crossed.push_back(this->ShellOfTriangle[t]);
    }
  }
  // Shells crossed an odd number of times.
  std::sort(crossed.begin(), crossed.end());
  std::vector<std::int32_t> odd;
  for (std::size_t i = 0; i < crossed.size();)
  {
    std::size_t j = i;
    while (j < crossed.size() && crossed[j] == crossed[i])
    {
      ++j;
    }
    if ((j - i) % 2 == 1)
    {
      odd.push_back(crossed[i]);
    }
    i = j;
  }
  return odd;
}

} // namespace dig
