// SPDX-License-Identifier: BSD-3-Clause
#include "digMeshReader.h"

#include "digMeshInput.h"
#include "digMessages.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellType.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkGeometryFilter.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <new>
#include <sstream>
#include <sys/stat.h>
#include <unordered_map>

#include <csignal>
#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define DIG_UNDER_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DIG_UNDER_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef DIG_UNDER_ADDRESS_SANITIZER
#define DIG_UNDER_ADDRESS_SANITIZER 0
#endif

namespace dig
{
namespace
{

const char* const Extensions[] = { ".vtp", ".vtk", ".vtu", ".stl", ".obj", ".ply", ".off" };

std::string LowerExtension(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = path.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

/// Thrown by the readers of our own with the message the user reads.
struct ReadError
{
  std::string Message;
};

template <typename... Parts>
[[noreturn]] void Fail(const Parts&... parts)
{
  std::ostringstream message;
  (message << ... << parts);
  throw ReadError{ message.str() };
}

/// The mesh as it is read: points, polygons, lines and vertices, ids checked on the way in.
struct MeshBuilder
{
  std::vector<double> Points; // x, y, z
  std::vector<vtkIdType> PolyOffsets{ 0 }, PolyIds;
  std::vector<vtkIdType> LineOffsets{ 0 }, LineIds;
  std::vector<vtkIdType> VertOffsets{ 0 }, VertIds;

  vtkIdType NumberOfPoints() const { return vtkIdType(this->Points.size() / 3); }
  void AddPoint(double x, double y, double z)
  {
    this->Points.push_back(x);
    this->Points.push_back(y);
    this->Points.push_back(z);
  }

  vtkSmartPointer<vtkPolyData> Build() const
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkDoubleArray> xyz;
    xyz->SetNumberOfComponents(3);
    xyz->SetNumberOfTuples(this->NumberOfPoints());
    std::copy(this->Points.begin(), this->Points.end(), xyz->GetPointer(0));
    vtkNew<vtkPoints> points;
    points->SetData(xyz);
    mesh->SetPoints(points);
    auto cells = [](const std::vector<vtkIdType>& offsets, const std::vector<vtkIdType>& ids) {
      vtkNew<vtkIdTypeArray> o, c;
      o->SetNumberOfValues(vtkIdType(offsets.size()));
      std::copy(offsets.begin(), offsets.end(), o->GetPointer(0));
      c->SetNumberOfValues(vtkIdType(ids.size()));
      std::copy(ids.begin(), ids.end(), c->GetPointer(0));
      auto array = vtkSmartPointer<vtkCellArray>::New();
      array->SetData(o, c);
      return array;
    };
    mesh->SetPolys(cells(this->PolyOffsets, this->PolyIds));
    if (this->LineIds.size() > 0)
    {
      mesh->SetLines(cells(this->LineOffsets, this->LineIds));
    }
    if (this->VertIds.size() > 0)
    {
      mesh->SetVerts(cells(this->VertOffsets, this->VertIds));
    }
    return mesh;
  }
};

bool ParseDouble(const char* begin, const char* end, double& value)
{
  if (begin == end)
  {
    return false;
  }
  if (*begin == '+') // from_chars does not take a leading plus, which text formats may write
  {
    ++begin;
  }
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end;
}

bool ParseInteger(const char* begin, const char* end, long long& value)
{
  if (begin != end && *begin == '+')
  {
    ++begin;
  }
  const auto result = std::from_chars(begin, end, value);
  return begin != end && result.ec == std::errc() && result.ptr == end;
}

/// A text file split into lines (with their numbers) and whitespace-separated tokens.
class TextReader
{
public:
  explicit TextReader(const std::string& text, char comment = '\0')
    : Text(text)
    , Comment(comment)
  {
  }

  /// The next line's tokens; false at the end of the file. Comments are dropped.
  bool NextLine(std::vector<std::string_view>& tokens)
  {
    tokens.clear();
    if (this->Position >= this->Text.size())
    {
      return false;
    }
    const std::size_t end = std::min(this->Text.find('\n', this->Position), this->Text.size());
    ++this->LineNumber;
    std::string_view line(this->Text.data() + this->Position, end - this->Position);
    this->Position = end + 1;
    if (this->Comment)
    {
      line = line.substr(0, std::min(line.find(this->Comment), line.size()));
    }
    Split(line, tokens);
    return true;
  }
  /// The next line that has tokens; false at the end of the file.
  bool NextNonEmptyLine(std::vector<std::string_view>& tokens)
  {
    while (this->NextLine(tokens))
    {
      if (!tokens.empty())
      {
        return true;
      }
    }
    return false;
  }
  std::size_t Line() const { return this->LineNumber; }
  std::size_t RemainingBytes() const
  {
    return this->Position < this->Text.size() ? this->Text.size() - this->Position : 0;
  }
  std::size_t Offset() const { return std::min(this->Position, this->Text.size()); }

  static void Split(std::string_view line, std::vector<std::string_view>& tokens)
  {
    std::size_t i = 0;
    while (i < line.size())
    {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
      {
        ++i;
      }
      const std::size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])))
      {
        ++i;
      }
      if (i > start)
      {
        tokens.push_back(line.substr(start, i - start));
      }
    }
  }

private:
  const std::string& Text;
  char Comment;
  std::size_t Position = 0;
  std::size_t LineNumber = 0;
};

std::string Quote(std::string_view token)
{
  std::string shown(token.substr(0, 40));
  for (char& c : shown)
  {
    if (!std::isprint(static_cast<unsigned char>(c)))
    {
      c = '?';
    }
  }
  return "'" + shown + (token.size() > 40 ? "...'" : "'");
}

double NumberAt(std::string_view token, std::size_t line, const char* what)
{
  double value;
  if (!ParseDouble(token.data(), token.data() + token.size(), value))
  {
    Fail("line ", line, ": ", what, " must be a number, got ", Quote(token));
  }
  if (!std::isfinite(value))
  {
    Fail("line ", line, ": ", what, " is ", Quote(token), " (NaN or infinite)");
  }
  return value;
}

long long IntegerAt(std::string_view token, std::size_t line, const char* what)
{
  long long value;
  if (!ParseInteger(token.data(), token.data() + token.size(), value))
  {
    Fail("line ", line, ": ", what, " must be an integer, got ", Quote(token));
  }
  return value;
}

bool EqualsIgnoringCase(std::string_view a, const char* b)
{
  const std::size_t n = std::strlen(b);
  if (a.size() != n)
  {
    return false;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
      std::tolower(static_cast<unsigned char>(b[i])))
    {
      return false;
    }
  }
  return true;
}

// --- OFF -------------------------------------------------------------------------------------
// [ST][C][N]OFF, then "vertices faces edges", then the vertices (x y z, plus normal, colour or
// texture values for the prefixed variants), then the faces "n i1 .. in [colour]", one per line.
void ReadOFF(const std::string& text, MeshBuilder& mesh)
{
  TextReader reader(text, '#');
  std::vector<std::string_view> tokens;
  if (!reader.NextNonEmptyLine(tokens))
  {
    Fail("the file is empty");
  }
  std::string keyword(tokens[0]);
  std::transform(keyword.begin(), keyword.end(), keyword.begin(),
    [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (keyword.size() < 3 || keyword.compare(keyword.size() - 3, 3, "OFF") != 0)
  {
    Fail(
      "line ", reader.Line(), ": an OFF file starts with the keyword OFF, got ", Quote(tokens[0]));
  }
  const std::string prefix = keyword.substr(0, keyword.size() - 3);
  std::size_t extraPerVertex = 0;
  std::size_t at = 0;
  if (prefix.compare(at, 2, "ST") == 0)
  {
    extraPerVertex += 2;
    at += 2;
  }
  const bool colours = at < prefix.size() && prefix[at] == 'C';
  at += colours ? 1 : 0;
  if (at < prefix.size() && prefix[at] == 'N')
  {
    extraPerVertex += 3;
    ++at;
  }
  if (at != prefix.size())
  {
    Fail("line ", reader.Line(), ": ", Quote(tokens[0]),
      " is not supported (OFF, COFF, NOFF, CNOFF and STOFF are: 3-D, no homogeneous coordinates)");
  }
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (!counts.empty() && EqualsIgnoringCase(counts[0], "BINARY"))
  {
    Fail("line ", reader.Line(), ": binary OFF is not supported");
  }
  if (counts.empty() && !reader.NextNonEmptyLine(counts))
  {
    Fail("line ", reader.Line(), ": the file ends before the vertex and face counts");
  }
  if (counts.size() != 3)
  {
    Fail("line ", reader.Line(), ": expected 'vertices faces edges' (three integers), got ",
      counts.size(), " values");
  }
  const long long vertices = IntegerAt(counts[0], reader.Line(), "the vertex count");
  const long long faces = IntegerAt(counts[1], reader.Line(), "the face count");
  IntegerAt(counts[2], reader.Line(), "the edge count");
  if (vertices < 0 || faces < 0)
  {
    Fail("line ", reader.Line(), ": negative count (", vertices, " vertices, ", faces, " faces)");
  }
  // The counts size nothing before the data are there: a vertex line takes at least 6 bytes
  // ("0 0 0\n"), a face line 8 ("3 0 1 2\n"). Counts the file cannot hold are named when the
  // data run out or go wrong.
  const double bytesAfterCounts = double(reader.RemainingBytes());
  mesh.Points.reserve(3 * std::size_t(std::min<double>(double(vertices), bytesAfterCounts / 6.0)));
  try
  {
    for (long long v = 0; v < vertices; ++v)
    {
      if (!reader.NextNonEmptyLine(tokens))
      {
        Fail("line ", reader.Line(), ": the file ends after ", v, " of ", vertices, " vertices");
      }
      const std::size_t expected = 3 + extraPerVertex;
      if (tokens.size() < expected || (!colours && tokens.size() != expected) ||
        (colours && tokens.size() > expected + 4))
      {
        Fail("line ", reader.Line(), ": vertex ", v, " has ", tokens.size(), " values; ", keyword,
          " expects ", expected, colours ? " plus a colour of up to 4" : "");
      }
      double xyz[3];
      for (int a = 0; a < 3; ++a)
      {
        xyz[a] = NumberAt(tokens[std::size_t(a)], reader.Line(), "a coordinate");
      }
      for (std::size_t t = 3; t < tokens.size(); ++t)
      {
        double ignored;
        if (!ParseDouble(tokens[t].data(), tokens[t].data() + tokens[t].size(), ignored))
        {
          Fail("line ", reader.Line(), ": vertex ", v, ": ", Quote(tokens[t]), " is not a number");
        }
      }
      mesh.AddPoint(xyz[0], xyz[1], xyz[2]);
    }
    for (long long f = 0; f < faces; ++f)
    {
      if (!reader.NextNonEmptyLine(tokens))
      {
        Fail("line ", reader.Line(), ": the file ends after ", f, " of ", faces, " faces");
      }
      const long long n = IntegerAt(tokens[0], reader.Line(), "a face's vertex count");
      if (n < 3)
      {
        // A vertex line read as a face ("0 0 1") when the header counts too few vertices.
        Fail("line ", reader.Line(), ": face ", f, " has ", n,
          " vertices (a face needs at least 3)",
          f == 0 && tokens.size() == 3 ? "; it looks like a vertex: the header counts " +
              std::to_string(vertices) + " vertices"
                                       : std::string());
      }
      if (std::size_t(n) + 1 > tokens.size() || std::size_t(n) + 1 + 4 < tokens.size())
      {
        Fail("line ", reader.Line(), ": face ", f, " declares ", n, " vertices but the line has ",
          tokens.size() - 1, " values after the count (the indices, then a colour of up to 4)");
      }
      for (long long k = 1; k <= n; ++k)
      {
        const long long id = IntegerAt(tokens[std::size_t(k)], reader.Line(), "a vertex index");
        if (id < 0 || id >= vertices)
        {
          Fail("line ", reader.Line(), ": face ", f, " names vertex ", id, ", but the file has ",
            vertices, " vertices (0 .. ", vertices - 1, ")");
        }
        mesh.PolyIds.push_back(vtkIdType(id));
      }
      for (std::size_t t = std::size_t(n) + 1; t < tokens.size(); ++t)
      {
        double ignored;
        if (!ParseDouble(tokens[t].data(), tokens[t].data() + tokens[t].size(), ignored))
        {
          Fail(
            "line ", reader.Line(), ": face ", f, ": ", Quote(tokens[t]), " is not a colour value");
        }
      }
      mesh.PolyOffsets.push_back(vtkIdType(mesh.PolyIds.size()));
    }
  }
  catch (ReadError& failure)
  {
    const double needed = 6.0 * double(vertices) + 8.0 * double(faces) - 1.0;
    if (needed > bytesAfterCounts)
    {
      std::ostringstream counts;
      counts << " (the header declares " << vertices << " vertices and " << faces
             << " faces, more than the " << std::size_t(bytesAfterCounts)
             << " bytes after it can hold)";
      failure.Message += counts.str();
    }
    throw;
  }
  if (reader.NextNonEmptyLine(tokens))
  {
    Fail("line ", reader.Line(), ": unexpected ", Quote(tokens[0]), " after the last of ", faces,
      " faces (are the counts right?)");
  }
}

// --- OBJ -------------------------------------------------------------------------------------
// v x y z [w | r g b], f with i, i/t, i//n or i/t/n (1-based; negative: relative to the end),
// l and p kept as lines and vertices; everything else (normals, texture, groups, materials) is
// not geometry and is skipped.
void ReadOBJ(const std::string& text, MeshBuilder& mesh, std::vector<std::string>& warnings)
{
  TextReader reader(text, '#');
  std::vector<std::string_view> tokens;
  // Positive indices may name vertices that come later in the file: those are checked at the
  // end, with the line and kind they came from.
  struct ForwardReference
  {
    std::size_t Line;
    const char* Kind;
    long long Index;
  };
  std::vector<ForwardReference> forward;
  std::size_t faces = 0, lines = 0, points = 0;
  auto addElement = [&](std::vector<vtkIdType>& offsets, std::vector<vtkIdType>& ids,
                      const char* kind, std::size_t number, std::size_t minimum) {
    if (tokens.size() - 1 < minimum)
    {
      Fail("line ", reader.Line(), ": ", kind, " ", number, " has ", tokens.size() - 1,
        " vertices (at least ", minimum, " needed)");
    }
    const long long count = mesh.NumberOfPoints();
    for (std::size_t t = 1; t < tokens.size(); ++t)
    {
      const std::string_view entry = tokens[t];
      const std::string_view first = entry.substr(0, std::min(entry.find('/'), entry.size()));
      long long index;
      if (!ParseInteger(first.data(), first.data() + first.size(), index))
      {
        Fail("line ", reader.Line(), ": ", kind, " ", number, ": ", Quote(entry),
          " is not a vertex reference (i, i/t, i//n or i/t/n)");
      }
      if (index == 0)
      {
        Fail("line ", reader.Line(), ": ", kind, " ", number,
          " names vertex 0; OBJ numbers vertices from 1");
      }
      if (index < 0)
      {
        if (-index > count)
        {
          Fail("line ", reader.Line(), ": ", kind, " ", number, " names vertex ", index,
            " (relative), but only ", count, " vertices precede it");
        }
        index = count + index + 1;
      }
      else if (index > count)
      {
        forward.push_back({ reader.Line(), kind, index });
      }
      ids.push_back(vtkIdType(index - 1));
    }
    offsets.push_back(vtkIdType(ids.size()));
  };
  while (reader.NextLine(tokens))
  {
    // A backslash at the end of a line continues it.
    while (!tokens.empty() && tokens.back() == "\\")
    {
      tokens.pop_back();
      std::vector<std::string_view> more;
      if (!reader.NextLine(more))
      {
        break;
      }
      tokens.insert(tokens.end(), more.begin(), more.end());
    }
    if (tokens.empty())
    {
      continue;
    }
    if (tokens[0] == "v")
    {
      if (tokens.size() < 4 || tokens.size() > 8)
      {
        Fail("line ", reader.Line(), ": a vertex needs x y z (and at most w or a colour), got ",
          tokens.size() - 1, " values");
      }
      double xyz[3];
      for (int a = 0; a < 3; ++a)
      {
        xyz[a] = NumberAt(tokens[std::size_t(a + 1)], reader.Line(), "a coordinate");
      }
      for (std::size_t t = 4; t < tokens.size(); ++t)
      {
        NumberAt(tokens[t], reader.Line(), "a vertex value");
      }
      mesh.AddPoint(xyz[0], xyz[1], xyz[2]);
    }
    else if (tokens[0] == "f" || tokens[0] == "fo")
    {
      addElement(mesh.PolyOffsets, mesh.PolyIds, "face", ++faces, 3);
    }
    else if (tokens[0] == "l")
    {
      addElement(mesh.LineOffsets, mesh.LineIds, "line", ++lines, 2);
    }
    else if (tokens[0] == "p")
    {
      addElement(mesh.VertOffsets, mesh.VertIds, "point element", ++points, 1);
    }
  }
  const long long count = mesh.NumberOfPoints();
  for (const ForwardReference& reference : forward)
  {
    if (reference.Index > count)
    {
      Fail("line ", reference.Line, ": a ", reference.Kind, " names vertex ", reference.Index,
        ", but the file has ", count, " vertices (1 .. ", count, ")");
    }
  }
  if (lines + points > 0)
  {
    warnings.push_back(std::to_string(lines) + " lines and " + std::to_string(points) +
      " point elements of the OBJ file are not surfaces");
  }
}

// --- STL -------------------------------------------------------------------------------------
/// Welds points with bit-identical coordinates (an STL file repeats every point once per
/// triangle), as VTK's STL reader does.
class PointWelder
{
public:
  explicit PointWelder(MeshBuilder& mesh)
    : Mesh(mesh)
  {
  }
  vtkIdType Add(double x, double y, double z)
  {
    std::array<std::uint64_t, 3> key;
    std::memcpy(&key[0], &x, 8);
    std::memcpy(&key[1], &y, 8);
    std::memcpy(&key[2], &z, 8);
    const auto found = this->Ids.emplace(key, this->Mesh.NumberOfPoints());
    if (found.second)
    {
      this->Mesh.AddPoint(x, y, z);
    }
    return found.first->second;
  }

private:
  struct Hash
  {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const
    {
      std::uint64_t h = k[0] * 0x9E3779B97F4A7C15ull;
      h ^= k[1] + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
      h ^= k[2] + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
      return std::size_t(h);
    }
  };
  MeshBuilder& Mesh;
  std::unordered_map<std::array<std::uint64_t, 3>, vtkIdType, Hash> Ids;
};

void ReadBinarySTL(const std::string& bytes, MeshBuilder& mesh)
{
  std::uint32_t triangles;
  std::memcpy(&triangles, bytes.data() + 80, 4); // little-endian, as the format and x86
  PointWelder welder(mesh);
  mesh.PolyIds.reserve(std::size_t(triangles) * 3);
  mesh.PolyOffsets.reserve(std::size_t(triangles) + 1);
  for (std::uint32_t t = 0; t < triangles; ++t)
  {
    const char* record = bytes.data() + 84 + 50 * std::size_t(t);
    float v[9];
    std::memcpy(v, record + 12, sizeof(v)); // after the normal
    for (int k = 0; k < 3; ++k)
    {
      if (!std::isfinite(v[3 * k]) || !std::isfinite(v[3 * k + 1]) || !std::isfinite(v[3 * k + 2]))
      {
        Fail("byte ", 84 + 50 * std::size_t(t) + 12 + 12 * std::size_t(k), ": vertex ", k,
          " of triangle ", t, " has a NaN or infinite coordinate");
      }
      mesh.PolyIds.push_back(welder.Add(v[3 * k], v[3 * k + 1], v[3 * k + 2]));
    }
    mesh.PolyOffsets.push_back(vtkIdType(mesh.PolyIds.size()));
  }
}

/// solid [name] (facet normal nx ny nz / outer loop / vertex x y z (3 times) / endloop /
/// endfacet)* endsolid [name], any number of solids; keywords in any case.
void ReadASCIISTL(const std::string& text, MeshBuilder& mesh)
{
  TextReader reader(text);
  std::vector<std::string_view> tokens;
  PointWelder welder(mesh);
  enum class State
  {
    BeforeSolid,
    InSolid,
    AfterFacetNormal,
    InLoop,
    AfterLoop,
  } state = State::BeforeSolid;
  int vertices = 0;
  std::size_t facets = 0;
  auto expect = [&](bool condition, const char* what) {
    if (!condition)
    {
      Fail("line ", reader.Line(), ": expected ", what, ", got ",
        tokens.empty() ? std::string("an empty line") : Quote(tokens[0]));
    }
  };
  while (reader.NextLine(tokens))
  {
    if (tokens.empty())
    {
      continue;
    }
    const std::string_view word = tokens[0];
    switch (state)
    {
      case State::BeforeSolid:
        expect(EqualsIgnoringCase(word, "solid"), "'solid'");
        state = State::InSolid;
        break;
      case State::InSolid:
        if (EqualsIgnoringCase(word, "endsolid"))
        {
          state = State::BeforeSolid;
          break;
        }
        expect(EqualsIgnoringCase(word, "facet") && tokens.size() == 5 &&
            EqualsIgnoringCase(tokens[1], "normal"),
          "'facet normal nx ny nz' or 'endsolid'");
        for (int a = 2; a < 5; ++a)
        {
          double n;
          if (!ParseDouble(tokens[std::size_t(a)].data(),
                tokens[std::size_t(a)].data() + tokens[std::size_t(a)].size(), n))
          {
            Fail("line ", reader.Line(), ": the facet normal must be numbers, got ",
              Quote(tokens[std::size_t(a)]));
          }
        }
        state = State::AfterFacetNormal;
        break;
      case State::AfterFacetNormal:
        expect(tokens.size() == 2 && EqualsIgnoringCase(word, "outer") &&
            EqualsIgnoringCase(tokens[1], "loop"),
          "'outer loop'");
        state = State::InLoop;
        vertices = 0;
        break;
      case State::InLoop:
        if (EqualsIgnoringCase(word, "endloop"))
        {
          if (vertices != 3)
          {
            Fail("line ", reader.Line(), ": facet ", facets, " has ", vertices,
              " vertices (an STL facet has 3)");
          }
          mesh.PolyOffsets.push_back(vtkIdType(mesh.PolyIds.size()));
          state = State::AfterLoop;
          break;
        }
        expect(
          EqualsIgnoringCase(word, "vertex") && tokens.size() == 4, "'vertex x y z' or 'endloop'");
        if (++vertices > 3)
        {
          Fail("line ", reader.Line(), ": facet ", facets, " has more than 3 vertices");
        }
        {
          const double x = NumberAt(tokens[1], reader.Line(), "a coordinate");
          const double y = NumberAt(tokens[2], reader.Line(), "a coordinate");
          const double z = NumberAt(tokens[3], reader.Line(), "a coordinate");
          mesh.PolyIds.push_back(welder.Add(x, y, z));
        }
        break;
      case State::AfterLoop:
        expect(tokens.size() == 1 && EqualsIgnoringCase(word, "endfacet"), "'endfacet'");
        ++facets;
        state = State::InSolid;
        break;
    }
  }
  if (state != State::BeforeSolid)
  {
    Fail("line ", reader.Line(), ": the file ends inside ",
      state == State::InSolid ? "a solid (no 'endsolid')" : "a facet");
  }
}

void ReadSTL(const std::string& bytes, MeshBuilder& mesh)
{
  std::uint32_t triangles = 0;
  if (bytes.size() >= 84)
  {
    std::memcpy(&triangles, bytes.data() + 80, 4);
  }
  const double binarySize = 84.0 + 50.0 * double(triangles);
  if (bytes.size() >= 84 && double(bytes.size()) == binarySize)
  {
    ReadBinarySTL(bytes, mesh);
    return;
  }
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  const bool saysSolid = start != std::string::npos && bytes.size() - start >= 5 &&
    EqualsIgnoringCase(std::string_view(bytes).substr(start, 5), "solid");
  if (saysSolid)
  {
    try
    {
      ReadASCIISTL(bytes, mesh);
      return;
    }
    catch (const ReadError& ascii)
    {
      if (bytes.size() < 84)
      {
        throw;
      }
      Fail("neither ASCII STL (", ascii.Message, ") nor binary STL (the header declares ",
        triangles, " triangles, 84 + 50 x ", triangles, " = ", std::size_t(binarySize),
        " bytes, but the file has ", bytes.size(), ")");
    }
  }
  if (bytes.size() < 84)
  {
    Fail("too short for a binary STL (", bytes.size(), " bytes; the header alone is 84) and not ",
      "ASCII STL (which starts with 'solid')");
  }
  Fail(double(bytes.size()) < binarySize ? "truncated binary STL" : "binary STL of the wrong size",
    ": the header declares ", triangles, " triangles, 84 + 50 x ", triangles, " = ",
    std::size_t(binarySize), " bytes, but the file has ", bytes.size());
}

// --- PLY -------------------------------------------------------------------------------------
enum class PlyFormat
{
  ASCII,
  LittleEndian,
  BigEndian
};

struct PlyProperty
{
  std::string Name;
  int Bytes = 0; ///< size of the value (binary)
  bool Integer = false;
  bool Signed = false;
  bool IsList = false;
  int CountBytes = 0; ///< size of the list count (binary)
  bool CountSigned = false;
};

struct PlyElement
{
  std::string Name;
  long long Count = 0;
  std::vector<PlyProperty> Properties;
};

bool PlyType(std::string_view name, int& bytes, bool& integer, bool& isSigned)
{
  struct Type
  {
    const char* Name;
    int Bytes;
    bool Integer, Signed;
  };
  static const Type types[] = { { "char", 1, true, true }, { "int8", 1, true, true },
    { "uchar", 1, true, false }, { "uint8", 1, true, false }, { "short", 2, true, true },
    { "int16", 2, true, true }, { "ushort", 2, true, false }, { "uint16", 2, true, false },
    { "int", 4, true, true }, { "int32", 4, true, true }, { "uint", 4, true, false },
    { "uint32", 4, true, false }, { "float", 4, false, true }, { "float32", 4, false, true },
    { "double", 8, false, true }, { "float64", 8, false, true } };
  for (const Type& type : types)
  {
    if (name == type.Name)
    {
      bytes = type.Bytes;
      integer = type.Integer;
      isSigned = type.Signed;
      return true;
    }
  }
  return false;
}

/// Reads the values of a PLY body, ASCII or binary, with the position for messages.
class PlyBody
{
public:
  PlyBody(const std::string& bytes, std::size_t start, PlyFormat format)
    : Bytes(bytes)
    , Position(start)
    , Format(format)
  {
  }
  std::size_t Remaining() const
  {
    return this->Bytes.size() - std::min(this->Position, this->Bytes.size());
  }
  std::string Where() const
  {
    if (this->Format != PlyFormat::ASCII)
    {
      return "byte " + std::to_string(this->Position);
    }
    return "line " +
      std::to_string(
        1 + std::count(this->Bytes.begin(), this->Bytes.begin() + long(this->Position), '\n'));
  }
  double Value(int bytes, bool integer, bool isSigned, const char* what)
  {
    if (this->Format == PlyFormat::ASCII)
    {
      const std::string_view token = this->Token(what);
      double value;
      if (integer)
      {
        long long i;
        if (!ParseInteger(token.data(), token.data() + token.size(), i))
        {
          Fail(this->Where(), ": ", what, " must be an integer, got ", Quote(token));
        }
        value = double(i);
      }
      else if (!ParseDouble(token.data(), token.data() + token.size(), value))
      {
        Fail(this->Where(), ": ", what, " must be a number, got ", Quote(token));
      }
      return value;
    }
    if (this->Remaining() < std::size_t(bytes))
    {
      Fail(this->Where(), ": the file ends inside ", what);
    }
    unsigned char raw[8];
    std::memcpy(raw, this->Bytes.data() + this->Position, std::size_t(bytes));
    this->Position += std::size_t(bytes);
    if (this->Format == PlyFormat::BigEndian)
    {
      std::reverse(raw, raw + bytes);
    }
    if (!integer)
    {
      if (bytes == 4)
      {
        float f;
        std::memcpy(&f, raw, 4);
        return f;
      }
      double d;
      std::memcpy(&d, raw, 8);
      return d;
    }
    std::uint64_t u = 0;
    std::memcpy(&u, raw, std::size_t(bytes));
    if (isSigned && bytes < 8 && (u >> (8 * bytes - 1)) & 1)
    {
      return double(std::int64_t(u | (~std::uint64_t(0) << (8 * bytes))));
    }
    return double(u);
  }
  bool AtEnd()
  {
    if (this->Format != PlyFormat::ASCII)
    {
      return this->Remaining() == 0;
    }
    this->SkipSpace();
    return this->Position >= this->Bytes.size();
  }

private:
  void SkipSpace()
  {
    while (this->Position < this->Bytes.size() &&
      std::isspace(static_cast<unsigned char>(this->Bytes[this->Position])))
    {
      ++this->Position;
    }
  }
  std::string_view Token(const char* what)
  {
    this->SkipSpace();
    if (this->Position >= this->Bytes.size())
    {
      Fail(this->Where(), ": the file ends before ", what);
    }
    const std::size_t start = this->Position;
    while (this->Position < this->Bytes.size() &&
      !std::isspace(static_cast<unsigned char>(this->Bytes[this->Position])))
    {
      ++this->Position;
    }
    return std::string_view(this->Bytes).substr(start, this->Position - start);
  }

  const std::string& Bytes;
  std::size_t Position;
  PlyFormat Format;
};

void ReadPLY(const std::string& bytes, MeshBuilder& mesh)
{
  // The header: lines up to "end_header".
  std::size_t position = 0, lineNumber = 0;
  auto nextHeaderLine = [&](std::vector<std::string_view>& tokens) {
    if (position >= bytes.size())
    {
      Fail("line ", lineNumber, ": the file ends inside the header (no 'end_header')");
    }
    const std::size_t end = std::min(bytes.find('\n', position), bytes.size());
    ++lineNumber;
    std::string_view line(bytes.data() + position, end - position);
    position = end + 1;
    tokens.clear();
    TextReader::Split(line, tokens);
  };
  std::vector<std::string_view> tokens;
  nextHeaderLine(tokens);
  if (tokens.size() != 1 || tokens[0] != "ply")
  {
    Fail("line 1: a PLY file starts with the line 'ply'");
  }
  nextHeaderLine(tokens);
  PlyFormat format;
  if (tokens.size() != 3 || tokens[0] != "format")
  {
    Fail(
      "line ", lineNumber, ": expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
  }
  if (tokens[1] == "ascii")
  {
    format = PlyFormat::ASCII;
  }
  else if (tokens[1] == "binary_little_endian")
  {
    format = PlyFormat::LittleEndian;
  }
  else if (tokens[1] == "binary_big_endian")
  {
    format = PlyFormat::BigEndian;
  }
  else
  {
    Fail("line ", lineNumber, ": unknown PLY format ", Quote(tokens[1]));
  }
  if (tokens[2] != "1.0")
  {
    Fail("line ", lineNumber, ": PLY version ", Quote(tokens[2]), " is not supported (1.0 is)");
  }
  std::vector<PlyElement> elements;
  for (;;)
  {
    nextHeaderLine(tokens);
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info")
    {
      continue;
    }
    if (tokens[0] == "end_header")
    {
      break;
    }
    if (tokens[0] == "element")
    {
      if (tokens.size() != 3)
      {
        Fail("line ", lineNumber, ": expected 'element <name> <count>'");
      }
      PlyElement element;
      element.Name = std::string(tokens[1]);
      element.Count = IntegerAt(tokens[2], lineNumber, "the element count");
      if (element.Count < 0)
      {
        Fail("line ", lineNumber, ": negative element count ", element.Count);
      }
      elements.push_back(element);
      continue;
    }
    if (tokens[0] == "property")
    {
      if (elements.empty())
      {
        Fail("line ", lineNumber, ": a property before any element");
      }
      PlyProperty property;
      bool countInteger = false;
      if (tokens.size() == 5 && tokens[1] == "list")
      {
        property.IsList = true;
        bool valueSigned;
        if (!PlyType(tokens[2], property.CountBytes, countInteger, property.CountSigned) ||
          !countInteger || !PlyType(tokens[3], property.Bytes, property.Integer, valueSigned))
        {
          Fail("line ", lineNumber, ": unknown list types ", Quote(tokens[2]), " ",
            Quote(tokens[3]), " (the count must be an integer type)");
        }
        property.Signed = valueSigned;
        property.Name = std::string(tokens[4]);
      }
      else if (tokens.size() == 3)
      {
        if (!PlyType(tokens[1], property.Bytes, property.Integer, property.Signed))
        {
          Fail("line ", lineNumber, ": unknown property type ", Quote(tokens[1]));
        }
        property.Name = std::string(tokens[2]);
      }
      else
      {
        Fail("line ", lineNumber,
          ": expected 'property <type> <name>' or 'property list <count type> <type> <name>'");
      }
      elements.back().Properties.push_back(property);
      continue;
    }
    Fail("line ", lineNumber, ": unknown header line starting with ", Quote(tokens[0]));
  }

  // What must be there, before anything is allocated.
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr;
  double minimumBytes = 0.0;
  for (const PlyElement& element : elements)
  {
    double perItem = 0.0;
    for (const PlyProperty& p : element.Properties)
    {
      perItem += format == PlyFormat::ASCII ? 2.0 : double(p.IsList ? p.CountBytes : p.Bytes);
    }
    minimumBytes += perItem * double(element.Count);
    if (element.Name == "vertex")
    {
      vertex = &element;
    }
    else if (element.Name == "face")
    {
      face = &element;
    }
  }
  if (!vertex)
  {
    Fail("the header declares no 'vertex' element");
  }
  int xyz[3] = { -1, -1, -1 };
  for (std::size_t i = 0; i < vertex->Properties.size(); ++i)
  {
    const PlyProperty& p = vertex->Properties[i];
    for (int a = 0; a < 3; ++a)
    {
      if (p.Name == std::string(1, char('x' + a)))
      {
        if (p.IsList)
        {
          Fail("the vertex property '", p.Name, "' is a list; it must be a number");
        }
        xyz[a] = int(i);
      }
    }
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0)
  {
    Fail("the vertex element lacks an x, y or z property");
  }
  int indices = -1;
  if (face)
  {
    for (std::size_t i = 0; i < face->Properties.size(); ++i)
    {
      const PlyProperty& p = face->Properties[i];
      if (p.IsList && (p.Name == "vertex_indices" || p.Name == "vertex_index"))
      {
        indices = int(i);
      }
    }
    if (indices < 0)
    {
      Fail("the face element lacks the list property 'vertex_indices'");
    }
    if (!face->Properties[std::size_t(indices)].Integer)
    {
      Fail("the face property 'vertex_indices' must hold integers");
    }
  }
  // (The last ASCII value needs no separator after it.)
  if (format == PlyFormat::ASCII && minimumBytes > 0)
  {
    minimumBytes -= 1.0;
  }
  if (minimumBytes > double(bytes.size() - std::min(position, bytes.size())))
  {
    Fail("the header declares elements that need at least ", std::size_t(minimumBytes),
      " bytes, but ", bytes.size() - std::min(position, bytes.size()), " follow the header");
  }

  PlyBody body(bytes, position, format);
  const long long vertices = vertex->Count;
  // Where a value failed: the element, its item and the property, put into the message.
  const PlyElement* currentElement = nullptr;
  long long currentItem = 0;
  const PlyProperty* currentProperty = nullptr;
  try
  {
    for (const PlyElement& element : elements)
    {
      currentElement = &element;
      const bool isVertex = &element == vertex;
      const bool isFace = &element == face;
      if (isVertex)
      {
        mesh.Points.reserve(std::size_t(3 * element.Count));
      }
      for (long long item = 0; item < element.Count; ++item)
      {
        currentItem = item;
        double point[3] = { 0, 0, 0 };
        for (std::size_t i = 0; i < element.Properties.size(); ++i)
        {
          const PlyProperty& p = element.Properties[i];
          currentProperty = &p;
          if (!p.IsList)
          {
            const double value = body.Value(p.Bytes, p.Integer, p.Signed, "a property value");
            for (int a = 0; a < 3; ++a)
            {
              if (isVertex && xyz[a] == int(i))
              {
                if (!std::isfinite(value))
                {
                  Fail(body.Where(), ": a NaN or infinite coordinate");
                }
                point[a] = value;
              }
            }
            continue;
          }
          const double count = body.Value(p.CountBytes, true, p.CountSigned, "a list count");
          const double itemBytes = format == PlyFormat::ASCII ? 2.0 : double(p.Bytes);
          if (count < 0 || count * itemBytes > double(body.Remaining()))
          {
            Fail(body.Where(), ": a list of ", (long long)count,
              " values, more than the rest of the file holds");
          }
          const bool isIndices = isFace && int(i) == indices;
          if (isIndices && count < 3)
          {
            Fail(body.Where(), ": ", (long long)count, " vertices (a face needs at least 3)");
          }
          for (long long k = 0; k < (long long)count; ++k)
          {
            const double value = body.Value(p.Bytes, p.Integer, p.Signed, "a list value");
            if (isIndices)
            {
              if (!(value >= 0.0 && value < double(vertices)))
              {
                Fail(body.Where(), ": it names vertex ", (long long)value, ", but the file has ",
                  vertices, " vertices (0 .. ", vertices - 1, ")");
              }
              mesh.PolyIds.push_back(vtkIdType(value));
            }
          }
          if (isIndices)
          {
            mesh.PolyOffsets.push_back(vtkIdType(mesh.PolyIds.size()));
          }
        }
        if (isVertex)
        {
          mesh.AddPoint(point[0], point[1], point[2]);
        }
      }
    }
  }
  catch (ReadError& failure)
  {
    if (currentElement && currentProperty)
    {
      const std::size_t colon = failure.Message.find(": ");
      const std::string context = currentElement->Name + " " + std::to_string(currentItem) +
        ", property '" + currentProperty->Name + "'";
      failure.Message = colon == std::string::npos
        ? context + ": " + failure.Message
        : failure.Message.substr(0, colon) + ": " + context + failure.Message.substr(colon);
    }
    throw;
  }
  if (!body.AtEnd())
  {
    Fail(body.Where(), ": data after the last element the header declares (", body.Remaining(),
      " bytes)");
  }
}

// --- VTK formats -----------------------------------------------------------------------------
/// Number of points a cell of `type` must have (0: any number from `minimum` on); false for the
/// types a surface cannot be taken from here.
bool CellShape(int type, vtkIdType& points, vtkIdType& minimum)
{
  points = 0;
  minimum = 1;
  switch (type)
  {
    case VTK_VERTEX:
      points = 1;
      return true;
    case VTK_POLY_VERTEX:
      minimum = 1;
      return true;
    case VTK_LINE:
      points = 2;
      return true;
    case VTK_POLY_LINE:
      minimum = 2;
      return true;
    case VTK_TRIANGLE:
      points = 3;
      return true;
    case VTK_TRIANGLE_STRIP:
      minimum = 3;
      return true;
    case VTK_POLYGON:
      minimum = 3;
      return true;
    case VTK_PIXEL:
    case VTK_QUAD:
      points = 4;
      return true;
    case VTK_TETRA:
      points = 4;
      return true;
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
      points = 8;
      return true;
    case VTK_WEDGE:
      points = 6;
      return true;
    case VTK_PYRAMID:
      points = 5;
      return true;
    case VTK_PENTAGONAL_PRISM:
      points = 10;
      return true;
    case VTK_HEXAGONAL_PRISM:
      points = 12;
      return true;
    default:
      return false;
  }
}

/// The cells of a data set read from a file must name existing points before any filter
/// walks them.
void CheckCells(
  vtkCellArray* cells, vtkIdType numberOfPoints, vtkIdType firstCellId, const char* kind)
{
  const std::string bad = CheckCellPointIds(cells, numberOfPoints, firstCellId, kind);
  if (!bad.empty())
  {
    throw ReadError{ bad };
  }
}

void CheckUnstructuredGrid(vtkUnstructuredGrid* grid)
{
  vtkCellArray* cells = grid->GetCells();
  vtkUnsignedCharArray* types = grid->GetCellTypesArray();
  const vtkIdType n = cells ? cells->GetNumberOfCells() : 0;
  if (n > 0 && (!types || types->GetNumberOfValues() != n))
  {
    Fail("the unstructured grid has ", n, " cells but ", types ? types->GetNumberOfValues() : 0,
      " cell types");
  }
  CheckCells(cells, grid->GetNumberOfPoints(), 0, nullptr);
  for (vtkIdType c = 0; c < n; ++c)
  {
    const int type = types->GetValue(c);
    vtkIdType points, minimum;
    if (!CellShape(type, points, minimum))
    {
      Fail("cell ", c, " has type ", type,
        ", which is not supported (linear cells only: vertices, lines, triangles, quads, "
        "polygons, strips, tetrahedra, hexahedra, wedges, pyramids, prisms)");
    }
    const vtkIdType size = cells->GetCellSize(c);
    if ((points > 0 && size != points) || (points == 0 && size < minimum))
    {
      Fail("cell ", c, " of type ", type, " has ", size, " points (",
        points > 0 ? std::to_string(points) : "at least " + std::to_string(minimum), " expected)");
    }
  }
}

vtkSmartPointer<vtkPolyData> CheckedPolyData(vtkPolyData* mesh)
{
  // Numbered as VTK numbers them: vertices, lines, polygons, strips.
  const vtkIdType n = mesh->GetNumberOfPoints();
  const vtkIdType lines = mesh->GetNumberOfVerts(), polys = lines + mesh->GetNumberOfLines();
  CheckCells(mesh->GetVerts(), n, 0, "vertex");
  CheckCells(mesh->GetLines(), n, lines, "line");
  CheckCells(mesh->GetPolys(), n, polys, "polygon");
  CheckCells(mesh->GetStrips(), n, polys + mesh->GetNumberOfPolys(), "triangle strip");
  return mesh;
}

vtkSmartPointer<vtkPolyData> SurfaceOf(vtkUnstructuredGrid* grid)
{
  CheckUnstructuredGrid(grid);
  vtkNew<vtkGeometryFilter> surface;
  surface->SetInputData(grid);
  surface->Update();
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(surface->GetOutput());
  return mesh;
}

/// Runs a VTK reader with its messages collected: the first error, or else the first warning,
/// becomes the failure (VTK's legacy reader only warns when a section is shorter than it says).
/// The executive's "returned failure for request" (a dump of the request's vtkInformation)
/// comes only when nothing better was said: it is replaced by a sentence.
void UpdateVTKReader(vtkAlgorithm* reader)
{
  ScopedMessageCapture capture;
  reader->Update();
  const MessageCollector* messages = capture.Collector();
  auto said = [](const std::string& message) {
    return message.find("returned failure for request") == std::string::npos;
  };
  for (const auto* list : { &messages->Errors, &messages->Warnings })
  {
    const auto first = std::find_if(list->begin(), list->end(), said);
    if (first != list->end())
    {
      throw ReadError{ *first };
    }
  }
  if (!messages->Errors.empty())
  {
    throw ReadError{ "VTK's reader failed on it without saying why (a count in the file may be "
                     "larger than its data)" };
  }
}

vtkSmartPointer<vtkPolyData> ReadVTKFile(const std::string& path, const std::string& extension)
{
  if (extension == ".vtp")
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName(path.c_str());
    UpdateVTKReader(reader);
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->ShallowCopy(reader->GetOutput());
    return CheckedPolyData(mesh);
  }
  if (extension == ".vtu")
  {
    vtkNew<vtkXMLUnstructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    UpdateVTKReader(reader);
    return CheckedPolyData(SurfaceOf(reader->GetOutput()));
  }
  vtkNew<vtkGenericDataObjectReader> reader;
  reader->SetFileName(path.c_str());
  UpdateVTKReader(reader);
  vtkDataObject* data = reader->GetOutput();
  if (auto* polyData = vtkPolyData::SafeDownCast(data))
  {
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->ShallowCopy(polyData);
    return CheckedPolyData(mesh);
  }
  if (auto* grid = vtkUnstructuredGrid::SafeDownCast(data))
  {
    return CheckedPolyData(SurfaceOf(grid));
  }
  Fail("the legacy VTK file holds ", data ? data->GetClassName() : "no data set",
    ", not polydata or an unstructured grid");
}

// --- VTK's readers, in a child process ------------------------------------------------------
// VTK's readers trust the counts and offsets of a file: TestFuzzMeshes found corrupted files on
// which they crash (a huge NumberOfStrips in a .vtp, an offset past the connectivity of a .vtu
// under a memory limit, a legacy .vtk of a bogus version whose cell sizes run past the data)
// or allocate without bound. So they run in a child process with limited memory and time; the
// child sends back the checked mesh (points and cells only) or the error through a pipe, and a
// crash of the child is an error, not the end of dig.

constexpr std::uint64_t MeshMessage = 0x4d45534844494731ull;  // "DIGMESH1"
constexpr std::uint64_t ErrorMessage = 0x4552524f52444731ull; // "DIGERRO1"

/// Moves all of the `bytes` at `at` through `transfer(at, count)`, which moves some of them the
/// way read() and write() do: again after EINTR, false when it moves none (end of the data, the
/// other end gone) or fails.
template <typename Byte, typename Transfer>
bool TransferAll(Byte* at, std::size_t bytes, Transfer&& transfer)
{
  while (bytes > 0)
  {
    const ssize_t n = transfer(at, bytes);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      return false;
    }
    at += n;
    bytes -= std::size_t(n);
  }
  return true;
}

/// Writes all of `bytes` to `fd`; false when the other end is gone.
bool WriteAll(int fd, const void* data, std::size_t bytes)
{
  return TransferAll(static_cast<const char*>(data), bytes,
    [fd](const char* at, std::size_t count) { return write(fd, at, count); });
}

/// The child's side: the points as doubles, then for vertices, lines, polygons and strips the
/// 64-bit offsets and connectivity, each array sent whole, without a copy.
void SendMesh(int fd, vtkPolyData* mesh)
{
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  if (mesh->GetPoints())
  {
    xyz->DeepCopy(mesh->GetPoints()->GetData()); // as doubles, whatever the file's type
  }
  const std::uint64_t header[2] = { MeshMessage, std::uint64_t(xyz->GetNumberOfTuples()) };
  bool sent = WriteAll(fd, header, sizeof(header)) &&
    WriteAll(fd, xyz->GetPointer(0), std::size_t(header[1]) * 24);
  for (vtkCellArray* cells :
    { mesh->GetVerts(), mesh->GetLines(), mesh->GetPolys(), mesh->GetStrips() })
  {
    vtkNew<vtkCellArray> empty;
    vtkCellArray* source = cells ? cells : empty.Get();
    source->ConvertTo64BitStorage();
    vtkTypeInt64Array* offsets = source->GetOffsetsArray64();
    vtkTypeInt64Array* ids = source->GetConnectivityArray64();
    const std::uint64_t counts[2] = { std::uint64_t(offsets->GetNumberOfValues()),
      std::uint64_t(ids->GetNumberOfValues()) };
    sent = sent && WriteAll(fd, counts, sizeof(counts)) &&
      WriteAll(fd, offsets->GetPointer(0), std::size_t(counts[0]) * 8) &&
      WriteAll(fd, ids->GetPointer(0), std::size_t(counts[1]) * 8);
  }
}

void SendError(int fd, const std::string& message)
{
  const std::uint64_t header[2] = { ErrorMessage, message.size() };
  if (WriteAll(fd, header, sizeof(header)))
  {
    WriteAll(fd, message.data(), message.size());
  }
}

/// The parent's side of the pipe: exact reads until a deadline.
class Receiver
{
public:
  Receiver(int fd, double seconds)
    : Fd(fd)
    , Deadline(std::chrono::steady_clock::now() +
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(seconds)))
  {
  }
  /// False at the end of the data or at the deadline (TimedOut).
  bool Read(void* data, std::size_t bytes)
  {
    return TransferAll(static_cast<char*>(data), bytes, [this](char* at, std::size_t count) {
      return this->WaitForData() ? read(this->Fd, at, count) : ssize_t(-1);
    });
  }
  bool TimedOut = false;

private:
  /// Waits until the pipe has data; false at the deadline (TimedOut) or when poll fails, with
  /// errno other than EINTR then.
  bool WaitForData()
  {
    for (;;)
    {
      const double left =
        std::chrono::duration<double>(this->Deadline - std::chrono::steady_clock::now()).count();
      if (left <= 0)
      {
        this->TimedOut = true;
        errno = ETIMEDOUT;
        return false;
      }
      pollfd ready = { this->Fd, POLLIN, 0 };
      const int polled = poll(&ready, 1, int(std::min(left, 1.0) * 1000.0) + 1);
      if (polled > 0)
      {
        return true;
      }
      if (polled < 0 && errno != EINTR)
      {
        return false;
      }
    }
  }

  int Fd;
  std::chrono::steady_clock::time_point Deadline;
};

/// Receives what SendMesh or SendError sent: the mesh, or false with `error` (empty when the
/// data stopped short, e.g. because the child died). A count beyond `maximumValues` (what the
/// child's memory could hold) is refused before anything is allocated.
bool ReceiveMesh(
  Receiver& in, std::uint64_t maximumValues, vtkSmartPointer<vtkPolyData>& mesh, std::string& error)
{
  std::uint64_t header[2];
  if (!in.Read(header, sizeof(header)))
  {
    return false;
  }
  if (header[0] == ErrorMessage && header[1] < (1u << 20))
  {
    error.resize(std::size_t(header[1]));
    return in.Read(&error[0], error.size()) && (error = error.empty() ? "unknown" : error, false);
  }
  if (header[0] != MeshMessage || header[1] > maximumValues / 3)
  {
    error = "the reader's child process sent no mesh";
    return false;
  }
  mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkDoubleArray> xyz;
  xyz->SetNumberOfComponents(3);
  xyz->SetNumberOfTuples(vtkIdType(header[1]));
  if (!in.Read(xyz->GetPointer(0), std::size_t(header[1]) * 24))
  {
    return false;
  }
  vtkNew<vtkPoints> points;
  points->SetData(xyz);
  mesh->SetPoints(points);
  vtkSmartPointer<vtkCellArray> cells[4];
  for (auto& kind : cells)
  {
    std::uint64_t counts[2];
    if (!in.Read(counts, sizeof(counts)))
    {
      return false;
    }
    if (counts[0] < 1 || counts[0] > maximumValues || counts[1] > maximumValues)
    {
      error = "the reader's child process sent a mesh of impossible size";
      return false;
    }
    vtkNew<vtkTypeInt64Array> offsets, ids;
    offsets->SetNumberOfValues(vtkIdType(counts[0]));
    ids->SetNumberOfValues(vtkIdType(counts[1]));
    if (!in.Read(offsets->GetPointer(0), std::size_t(counts[0]) * 8) ||
      !in.Read(ids->GetPointer(0), std::size_t(counts[1]) * 8))
    {
      return false;
    }
    kind = vtkSmartPointer<vtkCellArray>::New();
    kind->SetData(offsets, ids);
  }
  mesh->SetVerts(cells[0]);
  mesh->SetLines(cells[1]);
  mesh->SetPolys(cells[2]);
  mesh->SetStrips(cells[3]);
  return true;
}

/// Runs `send(fd)` in a child process and `receive(in)` in the parent, which reads what the
/// child wrote to fd; receive returns false with the reason. The child has `cpuSeconds` of
/// processor time (a reader that loops gets SIGXCPU), `memoryBytes` of address space, no core
/// file and no output; the parent waits `seconds` at most. Throws ReadError when the child
/// crashed, looped or hung, or receive failed.
void RunReaderInChild(const std::function<void(int fd)>& send,
  const std::function<bool(Receiver& in, std::string& error)>& receive, double cpuSeconds,
  double seconds, rlim_t memoryBytes)
{
  int channel[2];
  if (pipe(channel) != 0)
  {
    Fail("cannot start the reader (", std::strerror(errno), ")");
  }
  std::fflush(nullptr);
  const pid_t child = fork();
  if (child < 0)
  {
    close(channel[0]);
    close(channel[1]);
    Fail("cannot start the reader (", std::strerror(errno), ")");
  }
  if (child == 0)
  {
    close(channel[0]);
    for (int signal : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT })
    {
      std::signal(signal, SIG_DFL); // a crash here is the parent's to report
    }
    std::signal(SIGPIPE, SIG_IGN);
    prctl(PR_SET_PDEATHSIG, SIGKILL); // never outlive dig
    // VTK's messages are collected; what else a failing reader prints (a failed assert) is not
    // dig's to show: its exit status says it.
    const int quiet = open("/dev/null", O_WRONLY);
    if (quiet >= 0)
    {
      dup2(quiet, STDOUT_FILENO);
      dup2(quiet, STDERR_FILENO);
    }
    const rlimit noCore = { 0, 0 };
    setrlimit(RLIMIT_CORE, &noCore);
    // A reader that loops (VTK's legacy reader does at some truncated sections) runs out of
    // processor time: SIGXCPU.
    const rlimit processorTime = { rlim_t(cpuSeconds), rlim_t(cpuSeconds) + 1 };
    setrlimit(RLIMIT_CPU, &processorTime);
#if !DIG_UNDER_ADDRESS_SANITIZER // its shadow memory needs a huge address space
    const rlimit memory = { memoryBytes, memoryBytes };
    setrlimit(RLIMIT_AS, &memory);
#endif
    try
    {
      send(channel[1]);
    }
    catch (const ReadError& failure)
    {
      SendError(channel[1], failure.Message);
    }
    catch (const std::bad_alloc&)
    {
      SendError(
        channel[1], "out of memory while reading it (a count in the file is larger than its data)");
    }
    catch (const std::exception& failure)
    {
      SendError(channel[1], std::string("VTK's reader failed on it (") + failure.what() + ")");
    }
    _exit(0);
  }
  close(channel[1]);
  Receiver in(channel[0], seconds);
  std::string error;
  const bool received = receive(in, error);
  close(channel[0]);
  if (in.TimedOut)
  {
    kill(child, SIGKILL);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (in.TimedOut)
  {
    Fail("VTK's reader did not finish within ", int(seconds), " s");
  }
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
  {
    Fail("VTK's reader did not finish within ", int(cpuSeconds),
      " s of processor time (it loops on a corrupt file)");
  }
  if (WIFSIGNALED(status))
  {
    Fail("VTK's reader crashed on it (", strsignal(WTERMSIG(status)),
      "): the file is corrupt or not what its extension says");
  }
  if (!received)
  {
    Fail(
      error.empty() ? std::string("the reader's child process sent an incomplete result") : error);
  }
}

vtkSmartPointer<vtkPolyData> ReadVTKFileInChild(
  const std::string& path, const std::string& extension, std::size_t fileSize)
{
  // Processor time enough for a large file (VTK reads tens of MB/s), not for a reader that
  // loops; the wall-clock deadline only catches a child that waits for something. Memory
  // enough for any mesh the file can hold (compressed data expand), not for a corrupt count.
  const double cpuSeconds = std::floor(1.0 + double(fileSize) / 2.0e6);
  const rlim_t memoryBytes = std::max<rlim_t>(rlim_t(4) << 30, rlim_t(fileSize) * 200);
  vtkSmartPointer<vtkPolyData> mesh;
  RunReaderInChild([&](int fd) { SendMesh(fd, ReadVTKFile(path, extension)); },
    [&](Receiver& in, std::string& error) {
      return ReceiveMesh(in, std::uint64_t(memoryBytes / 8), mesh, error);
    },
    cpuSeconds, 5.0 + 10.0 * cpuSeconds, memoryBytes);
  return CheckedPolyData(mesh);
}

bool LoadFile(const std::string& path, std::string& bytes, std::string& error)
{
  struct stat info;
  if (stat(path.c_str(), &info) != 0)
  {
    error = std::string("cannot open it (") + std::strerror(errno) + ")";
    return false;
  }
  if (!S_ISREG(info.st_mode))
  {
    error = "it is not a regular file";
    return false;
  }
  std::ifstream file(path, std::ios::binary);
  if (!file)
  {
    error = std::string("cannot open it (") + std::strerror(errno) + ")";
    return false;
  }
  bytes.resize(std::size_t(info.st_size));
  file.read(&bytes[0], std::streamsize(bytes.size()));
  if (std::size_t(file.gcount()) != bytes.size())
  {
    error = "cannot read all of it";
    return false;
  }
  return true;
}

} // namespace

std::string AcceptedMeshExtensions()
{
  std::string list;
  for (const char* extension : Extensions)
  {
    list += (list.empty() ? "" : ", ") + std::string(extension);
  }
  return list;
}

bool IsMeshExtension(const std::string& path)
{
  const std::string extension = LowerExtension(path);
  return std::find_if(std::begin(Extensions), std::end(Extensions),
           [&](const char* e) { return extension == e; }) != std::end(Extensions);
}

std::string RunGuardedInChild(const std::function<std::string()>& work, double cpuSeconds)
{
  try
  {
    std::string result;
    RunReaderInChild([&](int fd) { SendError(fd, work()); },
      [&](Receiver& in, std::string&) {
        std::uint64_t header[2];
        if (!in.Read(header, sizeof(header)) || header[0] != ErrorMessage ||
          header[1] >= (1u << 20))
        {
          return false;
        }
        result.resize(std::size_t(header[1]));
        return result.empty() || in.Read(&result[0], result.size());
      },
      cpuSeconds, 5.0 + 10.0 * cpuSeconds, rlim_t(4) << 30);
    return result;
  }
  catch (const ReadError& failure)
  {
    return failure.Message;
  }
}

vtkSmartPointer<vtkPolyData> ReadMesh(
  const std::string& path, std::string& error, std::vector<std::string>* warnings)
{
  error.clear();
  const std::string extension = LowerExtension(path);
  if (!IsMeshExtension(path))
  {
    error = "unknown extension '" + extension +
      "' (accepted, in any case: " + AcceptedMeshExtensions() + ")";
    return nullptr;
  }
  std::vector<std::string> ignored;
  std::vector<std::string>& notes = warnings ? *warnings : ignored;
  try
  {
    if (extension == ".vtp" || extension == ".vtu" || extension == ".vtk")
    {
      std::string bytes;
      struct stat info;
      if (stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode))
      {
        LoadFile(path, bytes, error); // for its message
        return nullptr;
      }
      return ReadVTKFileInChild(path, extension, std::size_t(info.st_size));
    }
    std::string bytes;
    if (!LoadFile(path, bytes, error))
    {
      return nullptr;
    }
    // A UTF-8 byte-order mark (Windows editors write one) is not part of the text formats. A
    // binary STL's 80-byte header may hold any bytes: there the mark goes only before "solid".
    if (bytes.compare(0, 3, "\xEF\xBB\xBF") == 0 &&
      (extension != ".stl" || EqualsIgnoringCase(std::string_view(bytes).substr(3, 5), "solid")))
    {
      bytes.erase(0, 3);
    }
    MeshBuilder mesh;
    if (extension == ".stl")
    {
      ReadSTL(bytes, mesh);
    }
    else if (extension == ".obj")
    {
      ReadOBJ(bytes, mesh, notes);
    }
    else if (extension == ".ply")
    {
      ReadPLY(bytes, mesh);
    }
    else
    {
      ReadOFF(bytes, mesh);
    }
    return mesh.Build();
  }
  catch (const ReadError& failure)
  {
    error = failure.Message;
  }
  catch (const std::bad_alloc&)
  {
    error = "out of memory while reading it";
  }
  return nullptr;
}

} // namespace dig
