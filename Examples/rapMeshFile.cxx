#include "rapMeshFile.h"

#include "rapMessageObserver.h"
#include "rapPLYFile.h"
#include "rapPolyData.h"
#include "rapXMLFile.h"

#include "vtkCellArray.h"
#include "vtkCell.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkExecutive.h"
#include "vtkGenericCell.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyDataReader.h"
#include "vtkRectilinearGrid.h"
#include "vtkRectilinearGridReader.h"
#include "vtkSTLReader.h"
#include "vtkStructuredGrid.h"
#include "vtkStructuredGridReader.h"
#include "vtkStructuredPointsReader.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkUnstructuredGridReader.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <vtksys/SystemTools.hxx>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <new>
#include <sstream>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace
{
bool FileReadable(const std::string& path, std::string& why)
{
  if (!vtksys::SystemTools::FileExists(path))
  {
    why = "no such file";
    return false;
  }
  if (vtksys::SystemTools::FileIsDirectory(path))
  {
    why = "it is a directory";
    return false;
  }
  if (!vtksys::SystemTools::TestFileAccess(path, vtksys::TEST_FILE_READ))
  {
    why = "permission denied";
    return false;
  }
  return true;
}

// The whole word is a number (a NUL byte inside it is not: the readers
// parse C strings).
bool ParseNumber(const std::string& word, double& value)
{
  char* end = nullptr;
  value = std::strtod(word.c_str(), &end);
  return !word.empty() && end == word.c_str() + word.size();
}

// One logical OBJ line: backslash-newline continues it, as vtkOBJReader reads.
bool NextOBJLine(std::istream& in, std::string& line, long long& number)
{
  line.clear();
  std::string part;
  while (std::getline(in, part))
  {
    ++number;
    const bool more = !part.empty() && part.back() == '\\';
    line += more ? part.substr(0, part.size() - 1) + " " : part;
    if (!more)
    {
      return true;
    }
  }
  return !line.empty();
}

// The OBJ reference checks: what each line defines or refers to.
struct OBJState
{
  long long Total[3] = { 0, 0, 0 };   // v, vt, vn in the whole file
  long long SoFar[3] = { 0, 0, 0 };   // before the current line
  std::map<long long, long long> Bad; // vertex (1-based) -> line, NaN or infinite
};

const char* const kOBJKinds[3] = { "vertex", "texture coordinate", "normal" };

bool CheckOBJReference(const std::string& part, int kind, long long number,
  const OBJState& state, std::string& error)
{
  char* end = nullptr;
  const long long index = std::strtoll(part.c_str(), &end, 10);
  // vtkOBJReader counts a negative index back from what the file defined so far.
  const long long resolved = index < 0 ? state.SoFar[kind] + index + 1 : index;
  const long long limit = index < 0 ? state.SoFar[kind] : state.Total[kind];
  if (end != part.c_str() + part.size() || index == 0 || resolved < 1 || resolved > limit)
  {
    error = "line " + std::to_string(number) + " refers to " + kOBJKinds[kind] + " " +
      rap::PrintableWord(part) +
      ", but the file has " + std::to_string(limit) + (index < 0 ? " before that line" : "");
    return false;
  }
  const auto bad = kind == 0 ? state.Bad.find(resolved) : state.Bad.end();
  if (bad != state.Bad.end())
  {
    error = "line " + std::to_string(number) + " uses vertex " + std::to_string(resolved) +
      ", whose coordinates (line " + std::to_string(bad->second) + ") are not finite numbers";
    return false;
  }
  return true;
}

// f, l and p lines: a, a/b, a//c or a/b/c per corner.
bool CheckOBJElement(std::istringstream& tokens, long long number, const OBJState& state,
  std::string& error)
{
  std::string token;
  while (tokens >> token)
  {
    size_t start = 0;
    for (int kind = 0; kind < 3 && start <= token.size(); ++kind)
    {
      const size_t slash = token.find('/', start);
      const std::string part =
        token.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
      if (!part.empty() && !CheckOBJReference(part, kind, number, state, error))
      {
        return false;
      }
      if (slash == std::string::npos)
      {
        break;
      }
      start = slash + 1;
    }
  }
  return true;
}

// One OBJ line; second is false on the counting pass.
bool CheckOBJLine(const std::string& line, long long number, bool second, OBJState& state,
  std::string& error)
{
  std::istringstream tokens(line);
  std::string command;
  tokens >> command;
  const int kind = command == "v" ? 0 : (command == "vt" ? 1 : (command == "vn" ? 2 : -1));
  if (kind >= 0)
  {
    ++(second ? state.SoFar : state.Total)[kind];
  }
  if (!second && kind == 0)
  {
    for (int k = 0; k < 3; ++k)
    {
      std::string word;
      double value = 0.0;
      if (!(tokens >> word) || !ParseNumber(word, value))
      {
        error = "line " + std::to_string(number) + " defines a vertex without three numbers";
        return false;
      }
      if (!std::isfinite(value))
      {
        state.Bad.emplace(state.Total[0], number);
      }
    }
  }
  if (!second && command == "usemtl")
  {
    std::string name;
    tokens >> name;
    if (name.size() >= 100)
    {
      error = "line " + std::to_string(number) + " names a material of " +
        std::to_string(name.size()) + " characters; vtkOBJReader takes at most 99";
      return false;
    }
  }
  if (second && (command == "f" || command == "l" || command == "p"))
  {
    return CheckOBJElement(tokens, number, state, error);
  }
  return true;
}

bool CheckOBJFile(const std::string& path, std::string& error)
{
  std::ifstream in(path);
  OBJState state;
  std::string line, why;
  for (int pass = 0; pass < 2; ++pass)
  {
    in.clear();
    in.seekg(0);
    long long number = 0;
    while (NextOBJLine(in, line, number))
    {
      if (!CheckOBJLine(line, number, pass == 1, state, why))
      {
        error = "cannot read '" + path + "': " + why;
        return false;
      }
    }
  }
  return true;
}

// The number of values a legacy header line declares (0 for other lines):
// vtkDataReader allocates them all before it reads any.
double LegacyValues(const std::vector<std::string>& w)
{
  static const char* const kTypes[] = { "bit", "unsigned_char", "char", "short",
    "unsigned_short", "int", "unsigned_int", "long", "unsigned_long", "float", "double",
    "vtkIdType", "vtktypeint64", "vtktypeuint64", "string", "utf8_string", "variant" };
  auto number = [&w](size_t i) {
    double v = 0.0;
    return i < w.size() && ParseNumber(w[i], v) && v > 0.0 ? v : 0.0;
  };
  const std::string& key = w[0];
  if (key == "POINTS")
  {
    return 3.0 * number(1);
  }
  if (key == "VERTICES" || key == "LINES" || key == "POLYGONS" || key == "TRIANGLE_STRIPS" ||
    key == "CELLS")
  {
    return number(1) + number(2);
  }
  if (key == "CELL_TYPES" || key == "POINT_DATA" || key == "CELL_DATA" ||
    key == "X_COORDINATES" || key == "Y_COORDINATES" || key == "Z_COORDINATES")
  {
    return number(1);
  }
  if (key == "DIMENSIONS")
  {
    return number(1) * number(2) * number(3);
  }
  if (key == "LOOKUP_TABLE" || key == "TEXTURE_COORDINATES" || key == "SCALARS")
  {
    return 4.0 * number(2) + number(3); // table size; components
  }
  // A field array: NAME COMPONENTS TUPLES TYPE.
  for (const char* type : kTypes)
  {
    if (w.size() == 4 && w[3] == type)
    {
      return number(1) * number(2);
    }
  }
  return 0.0;
}

// An "INFORMATION n" block of a legacy file's METADATA: vtkDataReader reads
// n keys, NAME and DATA lines, and loops forever at the end of a file that
// has fewer. Reads up to the blank line that ends the block.
bool CheckLegacyInformation(
  std::istream& in, const std::vector<std::string>& w, long long& number, std::string& error)
{
  double keys = 0.0;
  if (w.size() < 2 || !ParseNumber(w[1], keys) || keys < 0.0 || keys != std::floor(keys))
  {
    error = "line " + std::to_string(number) + " is not 'INFORMATION count'";
    return false;
  }
  const long long first = number;
  long long names = 0, data = 0;
  std::string line;
  while (std::getline(in, line) && !line.empty())
  {
    ++number;
    names += line.rfind("NAME ", 0) == 0 ? 1 : 0;
    data += line.rfind("DATA ", 0) == 0 ? 1 : 0;
  }
  ++number;
  if (static_cast<double>(names) != keys || data != names)
  {
    error = "the metadata at line " + std::to_string(first) + " declares " +
      rap::PrintableWord(w[1]) +
      " keys, but has " + std::to_string(names) + " NAME and " + std::to_string(data) +
      " DATA lines";
    return false;
  }
  return true;
}

// vtkDataReader allocates what the header declares before reading it: a few
// bytes that declare 10^9 points would take gigabytes. Every value takes at
// least one byte of the file.
bool CheckLegacyFile(const std::string& path, std::string& error)
{
  const double size = static_cast<double>(vtksys::SystemTools::FileLength(path));
  std::ifstream in(path, std::ios::binary);
  std::string line;
  // The version decides how vtkDataReader reads cells: before 5.0 as counts
  // and lists, from 5.0 as OFFSETS and CONNECTIVITY arrays; it crashes on a
  // file whose version says one and whose cells are the other.
  std::getline(in, line);
  int major = -1, minor = -1;
  if (std::sscanf(line.c_str(), "# vtk DataFile Version %d.%d", &major, &minor) != 2 ||
    major < 1 || minor < 0)
  {
    error = "cannot read '" + path + "': its first line is not '# vtk DataFile Version M.m'";
    return false;
  }
  for (long long number = 2; std::getline(in, line); ++number)
  {
    if (major < 5 && (line.rfind("OFFSETS", 0) == 0 || line.rfind("CONNECTIVITY", 0) == 0))
    {
      error = "cannot read '" + path + "': line " + std::to_string(number) + " has " +
        rap::PrintableWord(line.substr(0, line.find(' '))) + ", which version " +
        std::to_string(major) + "." +
        std::to_string(minor) + " files do not have";
      return false;
    }
    std::istringstream tokens(line);
    std::vector<std::string> w;
    for (std::string word; w.size() < 5 && tokens >> word;)
    {
      w.push_back(word);
    }
    if (!w.empty() && w[0] == "INFORMATION" && !CheckLegacyInformation(in, w, number, error))
    {
      error = "cannot read '" + path + "': " + error;
      return false;
    }
    if (!w.empty() && LegacyValues(w) > size)
    {
      error = "cannot read '" + path + "': line " + std::to_string(number) + " ('" +
        rap::PrintableWord(w[0]) + " ...') declares more values than the file's " +
        std::to_string(static_cast<long long>(size)) + " bytes can hold";
      return false;
    }
  }
  return true;
}

// vtkSTLReader reads a truncated binary file without a word, and its point
// merging cannot place NaN points.
bool CheckSTLFile(const std::string& path, std::string& error)
{
  const double size = static_cast<double>(vtksys::SystemTools::FileLength(path));
  std::ifstream in(path, std::ios::binary);
  std::string why;
  if (vtksys::SystemTools::DetectFileType(path.c_str()) != vtksys::SystemTools::FileTypeText)
  {
    char header[84] = {};
    in.read(header, 84);
    std::uint32_t count = 0;
    std::memcpy(&count, header + 80, 4); // little-endian, as the format says
    if (size < 84.0 || 84.0 + 50.0 * count > size)
    {
      why = size < 84.0 ? "it is shorter than a binary STL header (84 bytes)"
                        : "its header declares " + std::to_string(count) + " triangles (" +
          std::to_string(static_cast<long long>(84.0 + 50.0 * count)) + " bytes), but it has " +
          std::to_string(static_cast<long long>(size)) + " bytes";
    }
    for (std::uint32_t t = 0; why.empty() && t < count; ++t)
    {
      float values[12];
      char record[50];
      in.read(record, 50);
      std::memcpy(values, record, sizeof values);
      for (int k = 3; k < 12 && why.empty(); ++k)
      {
        why = std::isfinite(values[k]) ? "" : "triangle " + std::to_string(t) +
            " has a NaN or infinite coordinate";
      }
    }
  }
  else
  {
    std::string line;
    for (long long number = 1; why.empty() && std::getline(in, line); ++number)
    {
      std::istringstream tokens(line);
      std::string word;
      double value = 0.0;
      tokens >> word;
      for (int k = 0; word == "vertex" && k < 3 && why.empty(); ++k)
      {
        const bool read = static_cast<bool>(tokens >> word) && ParseNumber(word, value);
        why = read && std::isfinite(value) ? "" : "line " + std::to_string(number) +
            " has a vertex without three finite numbers";
      }
    }
  }
  if (!why.empty())
  {
    error = "cannot read '" + path + "': " + why;
  }
  return why.empty();
}
}

namespace
{
// The legacy reader of the data set type the file declares (rather than
// vtkGenericDataObjectReader, whose inner reader nobody could observe).
vtkSmartPointer<vtkAlgorithm> NewLegacyReader(const std::string& path, std::string& error)
{
  vtkNew<vtkGenericDataObjectReader> probe;
  probe->SetFileName(path.c_str());
  vtkSmartPointer<vtkDataReader> reader;
  switch (probe->ReadOutputType())
  {
    case VTK_POLY_DATA:
      reader = vtkSmartPointer<vtkPolyDataReader>::New();
      break;
    case VTK_UNSTRUCTURED_GRID:
      reader = vtkSmartPointer<vtkUnstructuredGridReader>::New();
      break;
    case VTK_STRUCTURED_GRID:
      reader = vtkSmartPointer<vtkStructuredGridReader>::New();
      break;
    case VTK_RECTILINEAR_GRID:
      reader = vtkSmartPointer<vtkRectilinearGridReader>::New();
      break;
    case VTK_STRUCTURED_POINTS:
    case VTK_IMAGE_DATA:
      reader = vtkSmartPointer<vtkStructuredPointsReader>::New();
      break;
    default:
      error = "cannot read '" + path + "': it is not a legacy VTK file of a data set";
      return nullptr;
  }
  reader->SetFileName(path.c_str());
  return reader;
}

// A VTK XML reader for path, after its own check and rapXMLFile's.
template <class Reader>
vtkSmartPointer<vtkAlgorithm> NewXMLReader(
  const std::string& path, const char* kind, std::string& error)
{
  auto reader = vtkSmartPointer<Reader>::New();
  if (!reader->CanReadFile(path.c_str()))
  {
    error = "cannot read '" + path + "': it is not a VTK XML " + kind + " file";
    return nullptr;
  }
  if (!rap::CheckXMLFile(path, error))
  {
    return nullptr;
  }
  reader->SetFileName(path.c_str());
  return reader;
}

// The reader for path's extension, after the checks its format needs.
vtkSmartPointer<vtkAlgorithm> NewReader(const std::string& path, std::string& error)
{
  const std::string ext =
    vtksys::SystemTools::LowerCase(vtksys::SystemTools::GetFilenameLastExtension(path));
  if (ext == ".vtp")
  {
    return NewXMLReader<vtkXMLPolyDataReader>(path, "PolyData", error);
  }
  if (ext == ".vti")
  {
    return NewXMLReader<vtkXMLImageDataReader>(path, "ImageData", error);
  }
  if (ext == ".vtk")
  {
    return CheckLegacyFile(path, error) ? NewLegacyReader(path, error) : nullptr;
  }
  if (ext == ".ply" || ext == ".obj" || ext == ".stl")
  {
    const bool ok = ext == ".ply" ? rap::CheckPLYFile(path, error)
                                  : (ext == ".obj" ? CheckOBJFile(path, error)
                                                   : CheckSTLFile(path, error));
    if (!ok)
    {
      return nullptr;
    }
    vtkSmartPointer<vtkAbstractPolyDataReader> reader;
    if (ext == ".ply")
    {
      reader = vtkSmartPointer<vtkPLYReader>::New();
    }
    else if (ext == ".obj")
    {
      reader = vtkSmartPointer<vtkOBJReader>::New();
    }
    else
    {
      reader = vtkSmartPointer<vtkSTLReader>::New();
    }
    reader->SetFileName(path.c_str());
    return reader;
  }
  error = "unknown mesh file type '" + (ext.empty() ? std::string("(none)") : ext) + "' of '" +
    path + "' (use .vtp, .vtk, .ply, .obj, .stl, or .vti for a planar field)";
  return nullptr;
}

bool CheckArrays(vtkDataSet* data, std::string& error)
{
  for (vtkDataSetAttributes* arrays :
    { static_cast<vtkDataSetAttributes*>(data->GetPointData()),
      static_cast<vtkDataSetAttributes*>(data->GetCellData()) })
  {
    const bool points = arrays == data->GetPointData();
    const vtkIdType expected = points ? data->GetNumberOfPoints() : data->GetNumberOfCells();
    for (int i = 0; i < arrays->GetNumberOfArrays(); ++i)
    {
      vtkAbstractArray* a = arrays->GetAbstractArray(i);
      if (a && a->GetNumberOfTuples() != expected)
      {
        error = std::string(points ? "point" : "cell") + " array '" +
          (a->GetName() ? a->GetName() : "(unnamed)") + "' has " +
          std::to_string(a->GetNumberOfTuples()) + " tuples for " + std::to_string(expected) +
          (points ? " points" : " cells");
        return false;
      }
    }
  }
  return true;
}

// How many points a cell of type has: its fixed number, 0 for the types of
// any size that the surface filter takes (poly-vertex, poly-line, strip,
// polygon), -1 for the others (polyhedra, higher order, unknown types).
int PointsOfType(int type)
{
  static std::map<int, int> known;
  auto found = known.find(type);
  if (found != known.end())
  {
    return found->second;
  }
  int points = -1;
  if (type == VTK_POLY_VERTEX || type == VTK_POLY_LINE || type == VTK_TRIANGLE_STRIP ||
    type == VTK_POLYGON)
  {
    points = 0;
  }
  else if (type > VTK_EMPTY_CELL && type < VTK_POLYHEDRON)
  {
    vtkSmartPointer<vtkCell> cell = vtk::TakeSmartPointer(vtkGenericCell::InstantiateCell(type));
    points = cell && cell->GetNumberOfPoints() > 0 ? static_cast<int>(cell->GetNumberOfPoints()) : -1;
  }
  known.emplace(type, points);
  return points;
}

// A grid's cells: one type each, as many points as the type has, points
// that exist (vtkDataSetSurfaceFilter reads them without looking).
bool CheckUnstructuredGrid(vtkUnstructuredGrid* grid, std::string& error)
{
  vtkCellArray* cells = grid->GetCells();
  vtkUnsignedCharArray* types = grid->GetCellTypesArray();
  const vtkIdType np = grid->GetNumberOfPoints();
  const vtkIdType count = cells ? cells->GetNumberOfCells() : 0;
  if (!types || types->GetNumberOfTuples() != count)
  {
    error = "the grid has " + std::to_string(count) + " cells but " +
      std::to_string(types ? types->GetNumberOfTuples() : 0) + " cell types";
    return false;
  }
  vtkIdType cell = 0;
  auto it = vtk::TakeSmartPointer(cells->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell(), ++cell)
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    const int type = types->GetValue(cell), wanted = PointsOfType(type);
    if (wanted < 0 || (wanted > 0 && n != wanted) || n < 1)
    {
      error = "cell " + std::to_string(cell) + " has type " + std::to_string(type) + " and " +
        std::to_string(n) + " points" +
        (wanted > 0 ? "; that type has " + std::to_string(wanted)
                    : (wanted < 0 ? ", a type this program does not read" : ""));
      return false;
    }
    for (vtkIdType k = 0; k < n; ++k)
    {
      if (ids[k] < 0 || ids[k] >= np)
      {
        error = "cell " + std::to_string(cell) + " refers to point " + std::to_string(ids[k]) +
          ", but the grid has " + std::to_string(np) + " points";
        return false;
      }
    }
  }
  return true;
}

// What vtkDataSetSurfaceFilter would otherwise read out of bounds.
bool CheckGrid(vtkDataSet* data, std::string& error)
{
  auto* unstructured = vtkUnstructuredGrid::SafeDownCast(data);
  if (unstructured && !CheckUnstructuredGrid(unstructured, error))
  {
    return false;
  }
  int dims[3] = { 0, 0, 0 };
  if (auto* grid = vtkStructuredGrid::SafeDownCast(data))
  {
    grid->GetDimensions(dims);
    if (static_cast<double>(dims[0]) * dims[1] * dims[2] != grid->GetNumberOfPoints())
    {
      error = "the structured grid's dimensions do not match its number of points";
      return false;
    }
  }
  if (auto* grid = vtkRectilinearGrid::SafeDownCast(data))
  {
    grid->GetDimensions(dims);
    vtkDataArray* axes[3] = { grid->GetXCoordinates(), grid->GetYCoordinates(),
      grid->GetZCoordinates() };
    for (int k = 0; k < 3; ++k)
    {
      if (!axes[k] || axes[k]->GetNumberOfTuples() != dims[k])
      {
        error = "the rectilinear grid's coordinates do not match its dimensions";
        return false;
      }
    }
  }
  return CheckArrays(data, error);
}

// The checks of what was read (see the file description); why, or "".
std::string CheckRead(vtkPolyData* mesh, rap::MeshContent content)
{
  std::string error;
  if (!rap::CheckPointIds(mesh, error) || !CheckArrays(mesh, error))
  {
    return error;
  }
  if (content == rap::MeshContent::Surface)
  {
    const vtkIdType bad = rap::FirstNonFiniteSurfacePoint(mesh);
    return bad < 0 ? std::string()
                   : "point " + std::to_string(bad) +
        ", which a polygon uses, has a NaN or infinite coordinate";
  }
  vtkCellArray* lines = mesh->GetLines();
  auto it = vtk::TakeSmartPointer(lines->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      double p[3];
      mesh->GetPoint(ids[k], p);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      {
        return "point " + std::to_string(ids[k]) +
          ", which a line uses, has a NaN or infinite coordinate";
      }
    }
  }
  return std::string();
}

// Runs reader; the reason it failed, or "" (its warnings go to file).
std::string RunReader(vtkAlgorithm* reader, rap::MeshFile& file)
{
  rap::MessageObserver messages;
  messages.Watch(reader);
  // The legacy and PLY readers report short or damaged data only as
  // object-less warnings.
  messages.WatchUnownedMessages();
  bool updated = false;
  try
  {
    updated = reader->GetExecutive()->Update() != 0;
  }
  catch (const std::bad_alloc&)
  {
    // VTK's XML parser allocates each compressed block as its header says
    // before it reads it: a damaged 64-bit header asks for terabytes.
    return "VTK's reader ran out of memory: the file declares more data than it holds, or "
           "more than this machine has";
  }
  for (const rap::Message& m : messages.GetMessages())
  {
    if (m.IsError && m.Owned)
    {
      return m.Text;
    }
  }
  for (const rap::Message& m : messages.GetMessages())
  {
    if (!m.Owned)
    {
      return "VTK's reader found damaged data: " + m.Text;
    }
    file.Warnings.push_back(m.Text);
  }
  return updated ? std::string() : std::string("the reader failed without a message");
}
}

namespace
{
// Runs reader and turns a grid into its surface; the polygonal data, or
// why not ("" and a mesh on success).
std::string ReadData(vtkAlgorithm* reader, rap::MeshFile& file)
{
  std::string why = RunReader(reader, file);
  vtkDataSet* data = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (why.empty() && !data)
  {
    why = "it holds no data set";
  }
  file.Mesh = vtkPolyData::SafeDownCast(data);
  if (why.empty() && file.Mesh)
  {
    // Damaged offsets (not from 0 up to the connectivity's size) would make
    // every later reader of the cells, the isolated read's XML hand-over
    // first, run past the arrays or allocate without bound.
    for (vtkCellArray* cells : { file.Mesh->GetVerts(), file.Mesh->GetLines(),
           file.Mesh->GetPolys(), file.Mesh->GetStrips() })
    {
      if (cells && !cells->IsValid())
      {
        why = "its cells are damaged (a cell array's offsets do not fit its connectivity)";
        break;
      }
    }
  }
  auto* image = vtkImageData::SafeDownCast(data);
  int dims[3] = { 0, 0, 0 };
  if (image)
  {
    image->GetDimensions(dims);
  }
  if (why.empty() && image && (dims[0] == 1) + (dims[1] == 1) + (dims[2] == 1) == 1 &&
    CheckArrays(image, why))
  {
    // A planar image is a field for the image filters, not a surface.
    file.Image = image;
    return why;
  }
  if (why.empty() && !file.Mesh && CheckGrid(data, why))
  {
    vtkNew<vtkDataSetSurfaceFilter> surface;
    surface->SetInputData(data);
    surface->Update();
    file.Mesh = surface->GetOutput(); // held: the filter goes at the end of the block
  }
  return why;
}

// The child's side of ReadIsolated: reads, then writes its messages and
// the mesh (VTK XML, raw) to fd, and ends without running exit handlers.
[[noreturn]] void ReadInChild(vtkAlgorithm* reader, int fd)
{
  // A crash is the answer here, not a report: default handlers end the child.
  for (int signal : { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT })
  {
    std::signal(signal, SIG_DFL);
  }
  rap::MeshFile file;
  const std::string why = ReadData(reader, file);
  std::string out = why.empty() ? std::string() : "E" + why + "\n";
  for (const std::string& warning : file.Warnings)
  {
    out += "W" + warning + "\n";
  }
  out += file.Image ? "I\n" : "D\n";
  if (why.empty() && file.Image)
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(file.Image);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    writer->WriteToOutputStringOn();
    writer->Write();
    out += writer->GetOutputString();
  }
  else if (why.empty() && file.Mesh)
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(file.Mesh);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    writer->WriteToOutputStringOn();
    writer->Write();
    out += writer->GetOutputString();
  }
  for (size_t done = 0; done < out.size();)
  {
    const ssize_t n = write(fd, out.data() + done, out.size() - done);
    if (n <= 0)
    {
      _exit(1);
    }
    done += static_cast<size_t>(n);
  }
  _exit(0);
}

// All the child writes, until it closes the pipe or the time is up.
bool ReadPipe(int fd, double seconds, std::string& bytes)
{
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  char buffer[65536];
  while (true)
  {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      end - std::chrono::steady_clock::now());
    pollfd wait = { fd, POLLIN, 0 };
    if (left.count() <= 0 || poll(&wait, 1, static_cast<int>(left.count())) <= 0)
    {
      return false;
    }
    const ssize_t n = read(fd, buffer, sizeof buffer);
    if (n <= 0)
    {
      return n == 0;
    }
    bytes.append(buffer, static_cast<size_t>(n));
  }
}

// Takes the child's answer apart: messages, then the mesh (after "D") or
// the planar image (after "I").
std::string Decode(const std::string& bytes, rap::MeshFile& file)
{
  std::string why;
  size_t at = 0;
  while (at < bytes.size() && bytes[at] != 'D' && bytes[at] != 'I')
  {
    const size_t end = bytes.find('\n', at);
    const std::string text = bytes.substr(at + 1, end - at - 1);
    if (bytes[at] == 'E')
    {
      why = text;
    }
    else
    {
      file.Warnings.push_back(text);
    }
    at = end == std::string::npos ? bytes.size() : end + 1;
  }
  if (!why.empty() || at + 2 >= bytes.size())
  {
    return why.empty() ? std::string("it holds no data set") : why;
  }
  rap::MessageObserver messages;
  if (bytes[at] == 'I')
  {
    vtkNew<vtkXMLImageDataReader> reader;
    reader->ReadFromInputStringOn();
    reader->SetInputString(bytes.substr(at + 2));
    messages.Watch(reader);
    reader->Update();
    file.Image = reader->GetOutput();
  }
  else
  {
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->ReadFromInputStringOn();
    reader->SetInputString(bytes.substr(at + 2));
    messages.Watch(reader);
    reader->Update();
    file.Mesh = reader->GetOutput();
  }
  return messages.HasError() ? "its data could not be taken back: " + messages.GetFirstError()
                             : std::string();
}

// ReadData in a child process. VTK 9.1's legacy reader dereferences null
// pointers or hangs on damaged files that no check here foresees (found by
// fuzzing); then only the child goes, and the reason says so.
std::string ReadIsolated(vtkAlgorithm* reader, double seconds, rap::MeshFile& file)
{
  int fds[2];
  if (pipe(fds) != 0)
  {
    return ReadData(reader, file);
  }
  const pid_t child = fork();
  if (child < 0)
  {
    close(fds[0]);
    close(fds[1]);
    return ReadData(reader, file);
  }
  if (child == 0)
  {
    close(fds[0]);
    ReadInChild(reader, fds[1]);
  }
  close(fds[1]);
  std::string bytes;
  const bool finished = ReadPipe(fds[0], seconds, bytes);
  close(fds[0]);
  if (!finished)
  {
    kill(child, SIGKILL);
  }
  int status = 0;
  waitpid(child, &status, 0);
  if (!finished)
  {
    return "VTK's reader did not finish within " + std::to_string(static_cast<int>(seconds)) +
      " seconds; the file is damaged";
  }
  if (WIFSIGNALED(status) || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
  {
    return std::string("VTK's reader crashed on it (") +
      (WIFSIGNALED(status) ? strsignal(WTERMSIG(status)) : "it failed") + "); the file is damaged";
  }
  return Decode(bytes, file);
}
}

namespace rap
{
MeshFile ReadMeshFile(const std::string& path, MeshContent content)
{
  MeshFile file;
  std::string why;
  if (!FileReadable(path, why))
  {
    file.Error = "cannot open '" + path + "': " + why;
    return file;
  }
  vtkSmartPointer<vtkAlgorithm> reader = NewReader(path, file.Error);
  if (!reader)
  {
    return file;
  }
  // The legacy reader runs apart (ReadIsolated), with 10 s and 1 s per MB.
  const bool legacy = vtkDataReader::SafeDownCast(reader) != nullptr;
  const double seconds = 10.0 + static_cast<double>(vtksys::SystemTools::FileLength(path)) / 1e6;
  why = legacy ? ReadIsolated(reader, seconds, file) : ReadData(reader, file);
  vtkSmartPointer<vtkPolyData> mesh = file.Mesh;
  file.Mesh = nullptr;
  if (!why.empty())
  {
    file.Image = nullptr;
    file.Error = "cannot read '" + path + "': " + why;
    return file;
  }
  if (file.Image)
  {
    if (content != MeshContent::Surface)
    {
      file.Image = nullptr;
      file.Error = "'" + path + "' holds a planar image, not polylines to use as curves";
    }
    return file;
  }
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    file.Error = "'" + path + "' holds an empty mesh (no points)";
    return file;
  }
  const bool surface = content == MeshContent::Surface;
  if (surface ? mesh->GetNumberOfPolys() + mesh->GetNumberOfStrips() == 0
              : mesh->GetNumberOfLines() == 0)
  {
    file.Error = "'" + path + (surface ? "' has no polygons (" : "' has no polylines to use as curves (") +
      std::to_string(mesh->GetNumberOfCells()) +
      (surface ? " cells, none of them triangles, quads or polygons)" : " cells, none of them lines)");
    return file;
  }
  why = CheckRead(mesh, content);
  if (!why.empty())
  {
    file.Error = "cannot use '" + path + "': " + why;
    return file;
  }
  file.Mesh = mesh;
  return file;
}
}
