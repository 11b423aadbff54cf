// rap-illusion on broken input: damaged and truncated files of every format,
// indices past the last point, NaN coordinates, failing stages, warnings,
// writes that fail, surfaces of extreme scale, pictures that cannot be made.
// Each bad case exits 1 with one line naming the stage and the real reason,
// and leaves the folder as it was.
#include "rapProgramFixture.h"
#include "rapTestImages.h"
#include "vtkRAPFlowerSource.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkPolyDataWriter.h"
#include "vtkSTLWriter.h"
#include "vtkStripper.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <cmath>
#include <cstring>
#include <cstdint>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace rap;

namespace
{
class RapIllusionBadInput : public test::ProgramTest
{
protected:
  // The built-in flower as a triangle mesh, without its normals (so that a
  // scaled copy has no stale ones).
  static vtkSmartPointer<vtkPolyData> Flower()
  {
    vtkNew<vtkRAPFlowerSource> flower;
    flower->SetOutputTriangles(true);
    flower->Update();
    auto mesh = vtkSmartPointer<vtkPolyData>::New();
    mesh->DeepCopy(flower->GetOutput());
    mesh->GetPointData()->SetNormals(nullptr);
    return mesh;
  }

  // A legacy, PLY or STL writer's file, ASCII or binary.
  template <typename Writer>
  void Write(vtkPolyData* mesh, const std::string& name, bool binary = false)
  {
    vtkNew<Writer> writer;
    writer->SetInputData(mesh);
    writer->SetFileName((this->Dir + "/" + name).c_str());
    if (binary)
    {
      writer->SetFileTypeToBinary();
    }
    else
    {
      writer->SetFileTypeToASCII();
    }
    ASSERT_EQ(writer->Write(), 1) << name;
  }

  void WriteOBJ(vtkPolyData* mesh, const std::string& name)
  {
    vtkNew<vtkOBJWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName((this->Dir + "/" + name).c_str());
    ASSERT_EQ(writer->Write(), 1) << name;
  }

  void WriteVTP(vtkPolyData* mesh, const std::string& name)
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(mesh);
    writer->SetFileName((this->Dir + "/" + name).c_str());
    ASSERT_EQ(writer->Write(), 1) << name;
  }

  void Save(const std::string& name, const std::string& bytes)
  {
    std::ofstream(this->Dir + "/" + name, std::ios::binary) << bytes;
  }
  std::string Load(const std::string& name) { return ReadFile(this->Dir + "/" + name); }

  // The first `fraction` of a file, as a new file.
  void Truncate(const std::string& from, const std::string& to, double fraction)
  {
    const std::string bytes = this->Load(from);
    this->Save(to, bytes.substr(0, static_cast<size_t>(fraction * bytes.size())));
  }

  // A new point (a triangle), with a zero tuple in every point (cell) array
  // so that the arrays keep one tuple per point (cell).
  static vtkIdType AddPoint(vtkPolyData* mesh, double x, double y, double z)
  {
    for (int i = 0; i < mesh->GetPointData()->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* a = mesh->GetPointData()->GetArray(i);
      a->InsertTuple(a->GetNumberOfTuples(), std::vector<double>(a->GetNumberOfComponents(), 0.0).data());
    }
    return mesh->GetPoints()->InsertNextPoint(x, y, z);
  }
  static void AddTriangle(vtkPolyData* mesh, vtkIdType a, vtkIdType b, vtkIdType c)
  {
    for (int i = 0; i < mesh->GetCellData()->GetNumberOfArrays(); ++i)
    {
      vtkDataArray* array = mesh->GetCellData()->GetArray(i);
      array->InsertTuple(
        array->GetNumberOfTuples(), std::vector<double>(array->GetNumberOfComponents(), 0.0).data());
    }
    const vtkIdType ids[3] = { a, b, c };
    mesh->GetPolys()->InsertNextCell(3, ids);
  }

  // Share of the picture that is not the plain grey background.
  static double SurfaceShare(const test::RGBImage& image)
  {
    long long surface = 0;
    for (int y = 0; y < image.Height; ++y)
    {
      for (int x = 0; x < image.Width; ++x)
      {
        const std::uint8_t* p = image.At(x, y);
        surface += (std::abs(p[0] - 128) > 1 || std::abs(p[1] - 128) > 1 ||
                     std::abs(p[2] - 128) > 1)
          ? 1
          : 0;
      }
    }
    return static_cast<double>(surface) / (static_cast<double>(image.Width) * image.Height);
  }
};

// Replaces the first occurrence of what in text (which must hold it).
std::string Replace(std::string text, const std::string& what, const std::string& with)
{
  const size_t at = text.find(what);
  EXPECT_NE(at, std::string::npos) << what;
  return at == std::string::npos ? text : text.replace(at, what.size(), with);
}
}

TEST_F(RapIllusionBadInput, DamagedPLYFiles)
{
  vtkSmartPointer<vtkPolyData> flower = Flower();
  this->Write<vtkPLYWriter>(flower, "ascii.ply");
  this->Write<vtkPLYWriter>(flower, "binary.ply", true);
  const std::string ascii = this->Load("ascii.ply");
  const size_t body = ascii.find("end_header\n") + 11;
  ASSERT_GT(body, 11u);

  this->Save("garbage.ply", ascii.substr(0, body) + std::string(3000, '\xff') + "garbage");
  this->ExpectCleanFailure("garbage.ply", "read", "is too short for its header");
  this->Save("words.ply", ascii.substr(0, body) + "x y z\n" + ascii.substr(body));
  this->ExpectCleanFailure("words.ply", "read", "has 'x' where a number belongs");
  this->Truncate("binary.ply", "half.ply", 0.5);
  this->ExpectCleanFailure("half.ply", "read", "the file ends after");
  this->Truncate("ascii.ply", "cut.ply", 0.5);
  this->ExpectCleanFailure("cut.ply", "read", "fewer than the header's properties need");
  // The first face line ("3 a b c"): its first index past the last vertex.
  const size_t face = ascii.find("\n3 ", body) + 1;
  std::string bad = ascii;
  bad.replace(face, ascii.find(' ', face + 2) - face, "3 99999");
  this->Save("index.ply", bad);
  this->ExpectCleanFailure("index.ply", "read", "refers to vertex 99999, but the file has");
  this->Save("nox.ply", Replace(ascii, "property float x", "property float w"));
  this->ExpectCleanFailure("nox.ply", "read", "no scalar property 'x'");
  this->Save("noface.ply", Replace(ascii, "vertex_indices", "vertex_list"));
  this->ExpectCleanFailure("noface.ply", "read", "no integer list property 'vertex_indices'");
  this->Save("ok.ply", ascii);
  const test::ProgramResult ok = this->Run("-q ok.ply --size 160x120 -o ok.png");
  EXPECT_EQ(ok.Status, 0) << ok.Err;
}

TEST_F(RapIllusionBadInput, NaNCoordinatesRefusedWhereUsedIgnoredWhereNot)
{
  vtkSmartPointer<vtkPolyData> flower = Flower();
  // OBJ: vtkOBJReader would read "nan" as 0.
  this->WriteOBJ(flower, "flower.obj");
  const std::string obj = this->Load("flower.obj");
  const size_t v = obj.find("\nv ") + 3;
  std::string used = obj;
  used.replace(v, obj.find(' ', v) - v, "nan");
  this->Save("used.obj", used);
  this->ExpectCleanFailure("used.obj", "read", "whose coordinates (line");
  this->Save("unused.obj", obj + "v nan 0 1\n");
  test::ProgramResult r = this->Run("-q unused.obj --size 160x120 -o unused.png");
  EXPECT_EQ(r.Status, 0) << r.Err;

  // PLY: a used vertex, then one more vertex that no face uses.
  this->Write<vtkPLYWriter>(flower, "flower.ply");
  const std::string ply = this->Load("flower.ply");
  const size_t body = ply.find("end_header\n") + 11;
  std::string nan = ply;
  nan.replace(body, ply.find(' ', body) - body, "nan");
  this->Save("used.ply", nan);
  this->ExpectCleanFailure("used.ply", "read", "vertex 0 has a NaN or infinite coordinate");
  const std::string count = "element vertex " + std::to_string(flower->GetNumberOfPoints());
  std::string extra = Replace(ply, count, "element vertex " +
    std::to_string(flower->GetNumberOfPoints() + 1));
  extra.insert(extra.find("\n3 ") + 1, "nan inf 0\n");
  this->Save("unused.ply", extra);
  r = this->Run("-q unused.ply --size 160x120 -o unused.png");
  EXPECT_EQ(r.Status, 0) << r.Err;

  // VTK XML: a point no cell uses may be NaN, a used one may not.
  auto withNaN = vtkSmartPointer<vtkPolyData>::New();
  withNaN->DeepCopy(flower);
  const double nanPoint[3] = { std::nan(""), 0.0, 0.0 };
  AddPoint(withNaN, nanPoint[0], nanPoint[1], nanPoint[2]);
  this->WriteVTP(withNaN, "unused.vtp");
  r = this->Run("-q unused.vtp --size 160x120 -o unused.png");
  EXPECT_EQ(r.Status, 0) << r.Err;
  withNaN->GetPoints()->SetPoint(5, nanPoint);
  this->WriteVTP(withNaN, "used.vtp");
  this->ExpectCleanFailure("used.vtp", "read", "point 5, which a polygon uses, has a NaN");

  // Binary STL: every vertex is used; vtkSTLReader's merging cannot take NaN.
  this->Write<vtkSTLWriter>(flower, "flower.stl", true);
  std::string stl = this->Load("flower.stl");
  const float n = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&stl[84 + 12], &n, sizeof n);
  this->Save("nan.stl", stl);
  this->ExpectCleanFailure("nan.stl", "read", "triangle 0 has a NaN or infinite coordinate");
}

TEST_F(RapIllusionBadInput, TruncatedLegacyVTKSTLAndXMLFiles)
{
  vtkSmartPointer<vtkPolyData> flower = Flower();
  this->Write<vtkPolyDataWriter>(flower, "ascii.vtk");
  this->Write<vtkPolyDataWriter>(flower, "binary.vtk", true);
  this->Write<vtkSTLWriter>(flower, "binary.stl", true);
  this->Write<vtkSTLWriter>(flower, "ascii.stl");
  this->WriteVTP(flower, "flower.vtp");
  for (const double fraction : { 0.1, 0.5, 0.9 })
  {
    this->Truncate("ascii.vtk", "cut.vtk", fraction);
    this->ExpectCleanFailure("cut.vtk", "read", "VTK's reader found damaged data");
    this->Truncate("binary.vtk", "cut.vtk", fraction);
    this->ExpectCleanFailure("cut.vtk", "read", "VTK's reader found damaged data");
    this->Truncate("binary.stl", "cut.stl", fraction);
    this->ExpectCleanFailure("cut.stl", "read", "its header declares 16128 triangles");
    this->Truncate("ascii.stl", "cut.stl", fraction);
    this->ExpectCleanFailure("cut.stl", "read", "cannot read 'cut.stl'");
    this->Truncate("flower.vtp", "cut.vtp", fraction);
    this->ExpectCleanFailure("cut.vtp", "read", "cannot read 'cut.vtp'");
  }
}

TEST_F(RapIllusionBadInput, DamagedCellOffsetsAreRefused)
{
  // Found by fuzzing: a binary legacy polyline whose OFFSETS are text and a
  // count where the numbers should be. VTK's reader takes it; the offsets
  // then run from 0x007674... : the hand-over from the isolated read (VTK
  // XML) asked for exabytes.
  const std::string offsets("\x00vtkPoints\x00\x00\x00\x00\x00\x04", 16);
  const std::string connectivity(
    "\x00\x00\x00\x00\x00\x10\x00\x00\x00\x00\x00\x00\x00\x00\x00\x01"
    "\x00\x00\x00\x00\x00\x00\x00\x02\x00\x00\x00\x00\x00\x00\x00\x03",
    32);
  const std::string point0(12, '\0'), one("\x3f\x80\x00\x00", 4), zero(4, '\0');
  this->Save("lines.vtk",
    "# vtk DataFile Version 5.1\nvtk output\nBINARY\nDATASET POLYDATA\nPOINTS 4 float\n" +
      point0 + one + zero + zero + one + one + zero + one + one + zero + "\n" +
      "LINES 2 4\nOFFSETS vtktypeint64\n" + offsets + "\nCONNECTIVITY vtktypeint64\n" +
      connectivity + "\n");
  for (const char* use : { "lines.vtk", "--field curves:lines.vtk" })
  {
    this->ExpectCleanFailure(use, "read",
      "its cells are damaged (a cell array's offsets do not fit its connectivity)");
  }
}

TEST_F(RapIllusionBadInput, CompressedBlocksLargerThanTheFileAreRefused)
{
  // VTK's XML parser allocates each compressed block as the array's header
  // says: one damaged word of a 64-bit header asked for a terabyte
  // (std::bad_alloc, the program aborted), of a 32-bit one for gigabytes;
  // and it divides by the block size.
  struct Damage
  {
    const char* Header;
    int Word;       // which header word: 0 blocks, 1 block size, 3 first compressed size
    std::uint64_t Value;
    const char* Reason;
  };
  const Damage cases[] = {
    { "UInt64", 3, std::uint64_t(1) << 40, "compressed bytes, but the file holds" },
    { "UInt32", 3, 2431454014u, "compressed bytes, but the file holds" },
    { "UInt64", 1, std::uint64_t(1) << 33, "(more than 1 GiB)" },
    { "UInt32", 0, 4000000000u, "compressed blocks, more than the" },
    // Block sizes that do not add up: VTK's parser divides by the block
    // size (SIGFPE, found by fuzzing). The flower's points have 3 blocks of
    // 32768 bytes, the last of 31256.
    { "UInt32", 1, 0, "compressed blocks of 0 bytes" },
    { "UInt64", 1, 0, "compressed blocks of 0 bytes" },
    { "UInt32", 0, 0, "bytes but no blocks" },
    { "UInt32", 2, 40000, "larger than its blocks (32768 bytes)" },
  };
  for (const Damage& d : cases)
  {
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputData(Flower());
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    std::string(d.Header) == "UInt64" ? writer->SetHeaderTypeToUInt64()
                                      : writer->SetHeaderTypeToUInt32();
    writer->WriteToOutputStringOn();
    ASSERT_EQ(writer->Write(), 1);
    std::string bytes = writer->GetOutputString();
    // The first array's header starts right after the appended data's '_'.
    const size_t at = bytes.find('_', bytes.find("<AppendedData encoding=\"raw\">")) + 1;
    const int size = std::string(d.Header) == "UInt64" ? 8 : 4;
    for (int b = 0; b < size; ++b)
    {
      bytes[at + d.Word * size + b] = static_cast<char>((d.Value >> (8 * b)) & 0xff);
    }
    this->Save("damaged.vtp", bytes);
    this->ExpectCleanFailure("damaged.vtp", "read", d.Reason);
  }
}

TEST_F(RapIllusionBadInput, CellsPastTheLastPoint)
{
  auto bad = vtkSmartPointer<vtkPolyData>::New();
  bad->DeepCopy(Flower());
  AddTriangle(bad, 0, 1, 99999);
  this->Write<vtkPolyDataWriter>(bad, "bad.vtk");
  this->ExpectCleanFailure("bad.vtk", "read", "refers to point 99999, but the mesh has");
  this->WriteVTP(bad, "bad.vtp");
  this->ExpectCleanFailure("bad.vtp", "read", "refers to point 99999, but the mesh has");
}

TEST_F(RapIllusionBadInput, AFailingStageGivesItsNameAndTheFiltersOwnReason)
{
  auto mesh = Flower();
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName("T");
  tensors->SetNumberOfComponents(9);
  tensors->SetNumberOfTuples(mesh->GetNumberOfPoints());
  tensors->Fill(0.0);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    tensors->SetComponent(i, 0, 1.0);
  }
  mesh->GetPointData()->AddArray(tensors);
  this->WriteVTP(mesh, "tensors.vtp");
  // vtkRAPOrient's own words, after the stage that said them.
  this->ExpectCleanFailure("tensors.vtp --field tensors:T --symmetry 1", "orient",
    "point array 'T' holds tensors, whose lines have no sign");
}

TEST_F(RapIllusionBadInput, WarningsReachStderrAndQuietSilencesThem)
{
  auto mesh = Flower();
  // A degenerate triangle (three points on a line) the filters drop.
  const vtkIdType a = AddPoint(mesh, 0.0, 0.0, 0.0);
  const vtkIdType b = AddPoint(mesh, 0.1, 0.0, 0.0);
  const vtkIdType c = AddPoint(mesh, 0.2, 0.0, 0.0);
  AddTriangle(mesh, a, b, c);
  this->WriteVTP(mesh, "flat.vtp");
  const test::ProgramResult loud = this->Run("flat.vtp --size 160x120 -o loud.png");
  EXPECT_EQ(loud.Status, 0) << loud.Err;
  EXPECT_NE(loud.Err.find("rap-illusion: warning: crest lines: repaired the mesh: dropped 1 zero-area face"),
    std::string::npos)
    << loud.Err;
  // Once, though propagation and orientation repair the mesh the same way.
  EXPECT_EQ(loud.Err.find("repaired the mesh"), loud.Err.rfind("repaired the mesh")) << loud.Err;
  const test::ProgramResult quiet = this->Run("-q flat.vtp --size 160x120 -o quiet.png");
  EXPECT_EQ(quiet.Status, 0) << quiet.Err;
  EXPECT_TRUE(quiet.Err.empty()) << quiet.Err;
}

TEST_F(RapIllusionBadInput, FieldsWithoutDirectionsOnTheSurfaceGetAWarning)
{
  auto mesh = Flower();
  // Vectors along the surface's normals, and tensors with no preferred
  // direction: neither has a direction on the surface.
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(mesh);
  normals->SplittingOff();
  normals->Update();
  vtkDataArray* n = normals->GetOutput()->GetPointData()->GetNormals();
  ASSERT_EQ(n->GetNumberOfTuples(), mesh->GetNumberOfPoints());
  vtkNew<vtkDoubleArray> normal, iso;
  normal->SetName("Normal");
  normal->SetNumberOfComponents(3);
  iso->SetName("Iso");
  iso->SetNumberOfComponents(6);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    normal->InsertNextTuple(n->GetTuple3(i));
    iso->InsertNextTuple6(2.0, 2.0, 2.0, 0.0, 0.0, 0.0);
  }
  mesh->GetPointData()->AddArray(normal);
  mesh->GetPointData()->AddArray(iso);
  this->WriteVTP(mesh, "fields.vtp");
  test::ProgramResult r = this->Run("fields.vtp --field vectors:Normal --size 160x120 -o n.png");
  EXPECT_NE(r.Err.find("rap-illusion: warning: field: the vectors 'Normal' are normal to the "
                       "surface"),
    std::string::npos)
    << r.Err;
  r = this->Run("fields.vtp --field tensors:Iso --size 160x120 -o i.png");
  EXPECT_NE(r.Err.find("rap-illusion: warning: field: the tensors 'Iso' are isotropic"),
    std::string::npos)
    << r.Err;
  // A real field along the petals: no such warning.
  r = this->Run("fields.vtp --field vectors:PetalDirection --size 160x120 -o p.png");
  EXPECT_EQ(r.Status, 0) << r.Err;
  EXPECT_EQ(r.Err.find("noise"), std::string::npos) << r.Err;
}

TEST_F(RapIllusionBadInput, AFailedWriteLeavesNoFile)
{
  // The second output cannot be written: the first must not stay either.
  this->ExpectCleanFailure(
    "--size 160x120 --export mesh.vtp -o missing-dir/out.png", "write",
    "cannot write 'missing-dir/out.png'");
  // The export runs out of room (writes past a file size limit fail as on a
  // full disk): no export, no picture.
  test::ProgramLimits small;
  small.FileSize = 50000;
  this->ExpectCleanFailure("--size 160x120 --export mesh.vtp -o out.png", "write",
    "cannot write 'mesh.vtp': File too large", 1, small);
  // The export fits and the picture does not: neither stays.
  auto coarse = vtkSmartPointer<vtkPolyData>::New();
  {
    vtkNew<vtkRAPFlowerSource> flower;
    flower->SetThetaResolution(12);
    flower->SetPhiResolution(24);
    flower->Update();
    coarse->DeepCopy(flower->GetOutput());
  }
  this->WriteVTP(coarse, "coarse.vtp");
  // (Not refined: the export stays smaller than the picture.)
  test::ProgramResult r =
    this->Run("-q coarse.vtp --refine 0 --size 1280x720 --export m.vtp -o p.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const long long exported = static_cast<long long>(vtksys::SystemTools::FileLength(this->Dir + "/m.vtp"));
  const long long picture = static_cast<long long>(vtksys::SystemTools::FileLength(this->Dir + "/p.png"));
  ASSERT_LT(exported, picture / 2);
  test::ProgramLimits between;
  between.FileSize = (exported + picture) / 2;
  this->ExpectCleanFailure("coarse.vtp --refine 0 --size 1280x720 --export m2.vtp -o p2.png", "write",
    "cannot write 'p2.png'", 1, between);
}

TEST_F(RapIllusionBadInput, AFullDiskLeavesNoFile)
{
  // A real full disk: a 64 KiB tmpfs (needs root and mount rights; CI has them).
  const std::string disk = this->Dir + "/disk";
  ASSERT_TRUE(vtksys::SystemTools::MakeDirectory(disk));
  const std::string mount = "mount -t tmpfs -o size=64k tmpfs '" + disk + "' 2>/dev/null";
  if (std::system(mount.c_str()) != 0)
  {
    GTEST_SKIP() << "cannot mount a tmpfs here (not root, or no mount rights)";
  }
  const test::ProgramResult r = this->Run("-q --size 160x120 --export disk/mesh.vtp -o disk/out.png");
  vtksys::Directory left;
  left.Load(disk);
  const unsigned long files = left.GetNumberOfFiles();
  EXPECT_EQ(std::system(("umount '" + disk + "'").c_str()), 0);
  EXPECT_EQ(r.Status, 1) << r.Err;
  EXPECT_EQ(r.Err.rfind("rap-illusion: write: cannot write 'disk/mesh.vtp'", 0), 0u) << r.Err;
  EXPECT_EQ(files, 2u) << "files were left on the full disk"; // "." and ".."
}

TEST_F(RapIllusionBadInput, TinyAndHugeSurfacesLookLikeAUnitOne)
{
  vtkSmartPointer<vtkPolyData> unit = Flower();
  this->WriteVTP(unit, "unit.vtp");
  const std::string common = " --size 320x240 --no-background ";
  test::ProgramResult r = this->Run("-q unit.vtp" + common + "-o unit.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const double share = SurfaceShare(test::ReadPNG(this->Dir + "/unit.png"));
  EXPECT_GT(share, 0.1);
  for (const double scale : { 1e-30, 1e100 })
  {
    auto scaled = vtkSmartPointer<vtkPolyData>::New();
    scaled->DeepCopy(unit);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (vtkIdType i = 0; i < unit->GetNumberOfPoints(); ++i)
    {
      double p[3];
      unit->GetPoint(i, p);
      points->InsertNextPoint(scale * p[0] + 3.0 * scale, scale * p[1], scale * p[2]);
    }
    scaled->SetPoints(points);
    this->WriteVTP(scaled, "scaled.vtp");
    r = this->Run("-q scaled.vtp" + common + "-o scaled.png --export out.vtp");
    ASSERT_EQ(r.Status, 0) << scale << ": " << r.Err;
    EXPECT_NEAR(SurfaceShare(test::ReadPNG(this->Dir + "/scaled.png")), share, 0.1 * share)
      << "scale " << scale;
    // The export keeps the user's coordinates.
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((this->Dir + "/out.vtp").c_str());
    reader->Update();
    double p[3], q[3];
    reader->GetOutput()->GetPoint(7, p);
    points->GetPoint(7, q);
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(p[k], q[k]) << "scale " << scale;
    }
  }
}

TEST_F(RapIllusionBadInput, APictureWithoutTheSurfaceIsAnError)
{
  this->ExpectCleanFailure("--size 160x120 --zoom 0.001", "render", "the surface covers no pixel");
}

TEST_F(RapIllusionBadInput, APictureTooLargeForTheMemoryIsRefused)
{
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer cannot run under an address space limit";
#else
  test::ProgramLimits limits;
  limits.AddressSpace = 6LL << 30;
  this->ExpectCleanFailure("--size 16384x16384", "settings",
    "a 16384x16384 picture needs about", 1, limits);
#endif
}

TEST_F(RapIllusionBadInput, TriangleStripsRenderLikeTheirTriangles)
{
  vtkSmartPointer<vtkPolyData> triangles = Flower();
  vtkNew<vtkStripper> stripper;
  stripper->SetInputData(triangles);
  stripper->Update();
  vtkPolyData* strips = stripper->GetOutput();
  ASSERT_EQ(strips->GetNumberOfPolys(), 0);
  ASSERT_GT(strips->GetNumberOfStrips(), 10);
  this->WriteVTP(strips, "strips.vtp");
  this->WriteVTP(triangles, "triangles.vtp");
  for (const char* field : { "curvature", "crest" })
  {
    std::array<double, 5> bands[2];
    for (int k = 0; k < 2; ++k)
    {
      const std::string mesh = k == 0 ? "triangles.vtp" : "strips.vtp";
      const test::ProgramResult r = this->Run("-q " + mesh + " --field " + field +
        " --size 320x240 --no-background -o out.png");
      ASSERT_EQ(r.Status, 0) << mesh << ", " << field << ": " << r.Err;
      bands[k] = test::BandFractions(test::ReadPNG(this->Dir + "/out.png"), PatternStyle().Colours);
    }
    for (int b = 0; b < 4; ++b)
    {
      EXPECT_GT(bands[1][b], 0.002) << field << ", band " << b;
      EXPECT_NEAR(bands[1][b], bands[0][b], 0.01 + 0.1 * bands[0][b]) << field << ", band " << b;
    }
  }
}
