// rap-illusion end to end: the default picture, and one clear line (no file,
// no crash) for each kind of bad input.
#include "rapMath.h"
#include "rapProgramFixture.h"
#include "rapTestImages.h"
#include "rapTestMeshes.h"
#include "rapTestPolyData.h"
#include "vtkCrestLines.h"
#include "vtkFlowAdjust.h"
#include "vtkRAPFlowerSource.h"
#include "vtkRAPOrient.h"

#include "vtkCamera.h"
#include "vtkFieldData.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

using namespace rap;

namespace
{
class RapIllusionProgram : public test::ProgramTest
{
};
}

TEST_F(RapIllusionProgram, DefaultRunRendersTheFlower)
{
  const test::ProgramResult r = this->Run("");
  ASSERT_EQ(r.Status, 0) << r.Err;
  EXPECT_NE(r.Err.find("wrote illusion.png (1920x1080)"), std::string::npos) << r.Err;
  const test::RGBImage image = test::ReadPNG(this->Dir + "/illusion.png");
  EXPECT_EQ(image.Width, 1920);
  EXPECT_EQ(image.Height, 1080);
  const std::array<double, 5> bands = test::BandFractions(image, PatternStyle().Colours);
  // The four RAP colours are all there, each in a real share of the picture.
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_GT(bands[b], 0.005) << "band " << b;
  }
  // Not trivial: the flower covers a good part of the frame, the rest is grey.
  const double covered = bands[0] + bands[1] + bands[2] + bands[3];
  EXPECT_GT(covered, 0.08);
  EXPECT_LT(covered, 0.9);
  // And it moves: on the right-hand petal (along +x) the flow runs along the
  // petal, and it reverses across the crest lines along it (the petal's
  // ridge, seen as two lines a few tiles apart here). Decode horizontal bands
  // across the petal: the clear ones point along +x or -x, both ways appear,
  // in at most three runs (one per side of the two lines), not interleaved.
  // The flower is framed to 85 % of the height: the petal spans x 960 to
  // 1415 and y 440 to 630.
  std::vector<double> rows; // cos of the motion angle, bottom to top
  for (int y = 452; y + 16 <= 628; y += 16)
  {
    const test::Motion m = test::DecodeMotion(image, 1180, y, 1360, y + 16, PatternStyle().Colours);
    if (m.Pairs > 1500 && m.Strength > 0.015)
    {
      rows.push_back(std::cos(m.Angle));
    }
  }
  int forward = 0, backward = 0, alongPetal = 0, switches = 0;
  for (size_t k = 0; k < rows.size(); ++k)
  {
    alongPetal += std::abs(rows[k]) > 0.8 ? 1 : 0;
    forward += rows[k] > 0.8 ? 1 : 0;
    backward += rows[k] < -0.8 ? 1 : 0;
    switches += k > 0 && rows[k] * rows[k - 1] < 0.0 ? 1 : 0;
  }
  // Rows across a change of direction do not decode clearly: three runs
  // leave at least three clear rows.
  EXPECT_GE(forward, 1);
  EXPECT_GE(backward, 1);
  EXPECT_GE(forward + backward, 3);
  EXPECT_GE(alongPetal, static_cast<int>(rows.size()) - 2) << "rows: " << rows.size();
  EXPECT_LE(switches, 2) << "the two flows interleave instead of meeting at the ridge";
  // The program says what the picture achieves, and it is the shape cue.
  const size_t at = r.Err.find("opposite flow across ");
  ASSERT_NE(at, std::string::npos) << r.Err;
  EXPECT_GE(std::atoi(r.Err.c_str() + at + 21), 80) << r.Err.substr(at, 80);
}

TEST_F(RapIllusionProgram, OptionsShapeThePicture)
{
  const test::ProgramResult r =
    this->Run("-q -o out.png --size 320x240 --pattern circle --shading gooch --zoom 1.5 "
              "--elevation 20 --export mesh.vtp");
  ASSERT_EQ(r.Status, 0) << r.Err;
  EXPECT_TRUE(r.Err.empty()) << r.Err;
  const test::RGBImage image = test::ReadPNG(this->Dir + "/out.png");
  EXPECT_EQ(image.Width, 320);
  EXPECT_EQ(image.Height, 240);
  EXPECT_TRUE(this->Exists("mesh.vtp"));
  const test::ProgramResult help = this->Run("--help");
  EXPECT_EQ(help.Status, 0);
  for (const char* option : { "--output", "--size", "--view", "--azimuth", "--elevation", "--roll",
         "--zoom", "--tiling", "--resolve-zero-lines",
         "--field", "--symmetry", "--pattern", "--rap-size", "--no-flow-adjust",
         "--no-background", "--shading", "--unsharp", "--lic", "--export" })
  {
    EXPECT_NE(help.Out.find(option), std::string::npos) << option;
  }
}

TEST_F(RapIllusionProgram, CurvatureFieldRunsAcrossThePetals)
{
  const test::ProgramResult r = this->Run("-q --field curvature --size 640x360 -o out.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const test::RGBImage image = test::ReadPNG(this->Dir + "/out.png");
  // The right-hand petal lies along +x; its maximum curvature runs around it,
  // so the decoded motion there is vertical (either way), not along the petal.
  const test::Motion m =
    test::DecodeMotion(image, 390, 165, 440, 195, PatternStyle().Colours);
  EXPECT_GT(m.Pairs, 500);
  EXPECT_LT(std::abs(std::abs(m.Angle) - 1.5708), 0.5) << m.Angle;
}

TEST_F(RapIllusionProgram, MeshFileWithCrestLinesOrTheUsersCurves)
{
  // A mesh file (the flower, triangulated and written as .vtp) through the
  // default chain, then through the user's curves: a circle around the heart.
  vtkNew<vtkRAPFlowerSource> flower;
  flower->SetOutputTriangles(true);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(flower->GetOutputPort());
  writer->SetFileName((this->Dir + "/flower.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  test::ProgramResult r = this->Run("-q flower.vtp --size 480x270 -o crest.png --export crest.vtp");
  ASSERT_EQ(r.Status, 0) << r.Err;
  EXPECT_TRUE(this->Exists("crest.png"));

  flower->Update();
  vtkSmartPointer<vtkPolyData> circle = test::ClosedPolyline(64,
    [&flower](double phi)
    {
      // On the surface: the ring of flower points nearest to theta = 0.6 rad.
      const vtkIdType ring = 1 + static_cast<vtkIdType>(12 - 1) * flower->GetPhiResolution() +
        static_cast<vtkIdType>(std::lround(phi / (2.0 * rap::Pi) * flower->GetPhiResolution())) %
          flower->GetPhiResolution();
      const double* p = flower->GetOutput()->GetPoint(ring);
      return Vec3(p[0], p[1], p[2]);
    });
  writer->SetInputData(circle);
  writer->SetFileName((this->Dir + "/circle.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  r = this->Run("-q flower.vtp --field curves:circle.vtp --size 480x270 -o curves.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  EXPECT_TRUE(this->Exists("curves.png"));

  this->ExpectCleanFailure(
    "flower.vtp --field curves:nothere.vtp", "read", "cannot open 'nothere.vtp'");
  this->ExpectCleanFailure("--field curves:flower.vtp", "read", "has no polylines");
}

TEST_F(RapIllusionProgram, ExportCarriesTheFinalMotionAndTheMeasure)
{
  // The program prints what the picture achieves, and the exported mesh holds
  // the final motion of every cell, after flow adjustment: vtkFlowAdjust's
  // measure on the export, from the program's view, gives the printed share.
  const test::ProgramResult r = this->Run("--size 640x360 -o m.png --export m.vtp");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const size_t at = r.Err.find("opposite flow across ");
  ASSERT_NE(at, std::string::npos) << r.Err;
  const int printed = std::atoi(r.Err.c_str() + at + 21);
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName((this->Dir + "/m.vtp").c_str());
  reader->Update();
  vtkPolyData* exported = reader->GetOutput();
  vtkDataArray* motion = exported->GetCellData()->GetArray("RAPMotion");
  ASSERT_NE(motion, nullptr);
  EXPECT_EQ(motion->GetNumberOfComponents(), 3);
  EXPECT_EQ(motion->GetNumberOfTuples(), exported->GetNumberOfCells());
  ASSERT_NE(exported->GetPointData()->GetArray("RAPDirection"), nullptr);

  // The curves on the mesh (as vtkRAPOrient snaps the crest lines, found at
  // the program's scale) and the program's camera, both of which the export
  // carries.
  vtkDataArray* crestScale = exported->GetFieldData()->GetArray("RAPCrestScale");
  ASSERT_NE(crestScale, nullptr);
  ASSERT_EQ(crestScale->GetNumberOfValues(), 2);
  vtkNew<vtkCrestLines> crest;
  crest->SetInputData(exported);
  crest->SetScale(crestScale->GetComponent(0, 0));
  crest->SetMinimumLength(crestScale->GetComponent(1, 0));
  vtkNew<vtkRAPOrient> orient;
  orient->SetInputData(exported);
  orient->SetCurvesConnection(crest->GetOutputPort());
  orient->Update();
  vtkNew<vtkRenderer> renderer;
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkDataArray* record = exported->GetFieldData()->GetArray("RAPCamera");
  ASSERT_NE(record, nullptr);
  ASSERT_EQ(record->GetNumberOfValues(), 10);
  camera->SetPosition(record->GetComponent(0, 0), record->GetComponent(1, 0), record->GetComponent(2, 0));
  camera->SetFocalPoint(record->GetComponent(3, 0), record->GetComponent(4, 0), record->GetComponent(5, 0));
  camera->SetViewUp(record->GetComponent(6, 0), record->GetComponent(7, 0), record->GetComponent(8, 0));
  camera->SetViewAngle(record->GetComponent(9, 0));
  vtkNew<vtkFlowAdjust> measure;
  measure->SetInputData(exported);
  measure->SetCurvesConnection(orient->GetOutputPort(2));
  measure->SetCamera(camera);
  measure->SetImageSize(640, 360);
  measure->SetSideOffset(2.4);
  measure->AdjustOff();
  measure->Update();
  EXPECT_GT(measure->GetVisibleCurveLength(), 100.0);
  EXPECT_NEAR(100.0 * measure->GetOppositeShare(), printed, 2.0);
  EXPECT_GE(printed, 80);
}

TEST_F(RapIllusionProgram, MissingFile)
{
  this->ExpectCleanFailure("nothere.vtp", "read", "cannot open 'nothere.vtp': no such file");
}

TEST_F(RapIllusionProgram, UnknownExtension)
{
  std::ofstream(this->Dir + "/mesh.xyz") << "1 2 3\n";
  this->ExpectCleanFailure("mesh.xyz", "read", "unknown mesh file type '.xyz'");
}

TEST_F(RapIllusionProgram, UnreadableFile)
{
  std::ofstream(this->Dir + "/garbage.vtp") << "this is not XML at all\n";
  this->ExpectCleanFailure("garbage.vtp", "read", "cannot read 'garbage.vtp'");
  std::ofstream(this->Dir + "/garbage.vtk") << "# not a vtk file\n";
  this->ExpectCleanFailure("garbage.vtk", "read", "garbage.vtk");
  // A face that refers to a texture coordinate the file lacks (VTK 9.1's
  // reader would write out of bounds on it).
  std::ofstream(this->Dir + "/bad.obj")
    << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/3\n";
  this->ExpectCleanFailure(
    "bad.obj", "read", "line 5 refers to texture coordinate 2, but the file has 1");
}

TEST_F(RapIllusionProgram, EmptyMesh)
{
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(empty);
  writer->SetFileName((this->Dir + "/empty.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  // VTK's reader says why itself.
  this->ExpectCleanFailure("empty.vtp", "read", "cannot read 'empty.vtp': No Points element");
}

TEST_F(RapIllusionProgram, MeshWithoutPolygons)
{
  vtkSmartPointer<vtkPolyData> lines = rap::test::LineOnly();
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(lines);
  writer->SetFileName((this->Dir + "/lines.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  this->ExpectCleanFailure("lines.vtp", "read", "has no polygons");
}

TEST_F(RapIllusionProgram, MissingArray)
{
  this->ExpectCleanFailure("--field vectors:Nope", "field", "no point array 'Nope'");
}

TEST_F(RapIllusionProgram, MalformedOptions)
{
  this->ExpectCleanFailure("--size 12by4", "options", "--size expects WxH", 2);
  this->ExpectCleanFailure("--zoom fast", "options", "--zoom expects a number", 2);
  this->ExpectCleanFailure("--symmetry 3", "options", "--symmetry expects 1, 2 or 4", 2);
  this->ExpectCleanFailure("--pattern hexagon", "options", "--pattern expects", 2);
  this->ExpectCleanFailure("--field vectors:", "options", "--field expects", 2);
  this->ExpectCleanFailure("--bogus", "options", "unknown option '--bogus'", 2);
  this->ExpectCleanFailure("-o out.jpg", "options", "must be a .png file", 2);
  this->ExpectCleanFailure("--rap-size", "options", "--rap-size expects a number", 2);
}

// --interactive shows one surface in a window (TestRapInteractiveView drives
// the window): what would write files is refused before anything opens.
TEST_F(RapIllusionProgram, InteractiveRefusesWhatItCannotShow)
{
  this->ExpectCleanFailure(
    "--interactive --export m.vtp", "options", "--export does not go with --interactive", 2);
  this->ExpectCleanFailure("--interactive --street-art 1.6,4", "options",
    "--street-art does not go with --interactive", 2);
  const test::ProgramResult help = this->Run("--help");
  EXPECT_NE(help.Out.find("--interactive"), std::string::npos);
}

TEST_F(RapIllusionProgram, EnhancementsChangeWhatTheyShould)
{
  const std::string common = "-q --size 480x270 ";
  ASSERT_EQ(this->Run(common + "--no-background -o plain.png").Status, 0);
  ASSERT_EQ(this->Run(common + "-o background.png").Status, 0);
  ASSERT_EQ(this->Run(common + "--no-background --unsharp -o unsharp.png").Status, 0);
  ASSERT_EQ(this->Run(common + "--no-background --lic -o lic.png").Status, 0);
  const test::RGBImage plain = test::ReadPNG(this->Dir + "/plain.png");
  const test::RGBImage background = test::ReadPNG(this->Dir + "/background.png");
  const test::RGBImage unsharp = test::ReadPNG(this->Dir + "/unsharp.png");
  const test::RGBImage lic = test::ReadPNG(this->Dir + "/lic.png");
  auto grey = [](const std::uint8_t* p) {
    return std::abs(p[0] - 128) <= 1 && std::abs(p[1] - 128) <= 1 && std::abs(p[2] - 128) <= 1;
  };
  // Without background flow the corners are the plain grey; with it they are
  // RAP tiles (never the grey), in the complementary red and cyan.
  int plainGrey = 0, backgroundGrey = 0, red = 0, cyan = 0, corner = 0;
  for (int y = 0; y < 60; ++y)
  {
    for (int x = 0; x < 100; ++x)
    {
      ++corner;
      plainGrey += grey(plain.At(x, y)) ? 1 : 0;
      const std::uint8_t* p = background.At(x, y);
      backgroundGrey += grey(p) ? 1 : 0;
      red += (p[0] > 180 && p[1] < 110 && p[2] < 100) ? 1 : 0;
      cyan += (p[0] < 140 && p[1] > 190 && p[2] > 190) ? 1 : 0;
    }
  }
  EXPECT_EQ(plainGrey, corner);
  EXPECT_EQ(backgroundGrey, 0);
  EXPECT_GT(red, corner / 20);
  EXPECT_GT(cyan, corner / 5);
  // Unsharp masking darkens the background right next to the outline only.
  int darker = 0, changedFar = 0;
  for (int y = 0; y < plain.Height; ++y)
  {
    for (int x = 0; x < plain.Width; ++x)
    {
      const std::uint8_t* p = plain.At(x, y);
      const std::uint8_t* u = unsharp.At(x, y);
      if (grey(p))
      {
        const bool nearSurface = x > 0 && x + 1 < plain.Width && (!grey(plain.At(x - 1, y)) ||
                                   !grey(plain.At(x + 1, y)));
        darker += (nearSurface && u[0] + 10 < p[0]) ? 1 : 0;
        changedFar += (x < 20 && u[0] != p[0]) ? 1 : 0;
      }
    }
  }
  EXPECT_GT(darker, 100);
  EXPECT_EQ(changedFar, 0);
  // LIC streaks the surface and leaves the background alone.
  double surfaceDifference = 0.0;
  int surfacePixels = 0, backgroundChanged = 0;
  for (int y = 0; y < plain.Height; ++y)
  {
    for (int x = 0; x < plain.Width; ++x)
    {
      const std::uint8_t* p = plain.At(x, y);
      const std::uint8_t* l = lic.At(x, y);
      if (grey(p))
      {
        backgroundChanged += (l[0] != p[0]) ? 1 : 0;
        continue;
      }
      surfaceDifference += std::abs(static_cast<int>(l[1]) - p[1]);
      ++surfacePixels;
    }
  }
  // (Singular cells on the surface are filled with the same neutral grey; a
  // few such pixels do change.)
  EXPECT_LT(backgroundChanged, 30);
  EXPECT_GT(surfaceDifference / surfacePixels, 8.0);
}

TEST_F(RapIllusionProgram, UnwritableOutputLeavesNoFile)
{
  this->ExpectCleanFailure(
    "-o missing-dir/out.png", "write", "cannot write 'missing-dir/out.png'");
}

namespace
{
// Edges of the exported mesh whose two FieldDirection vectors are more than
// 60 degrees apart (as lines).
int FieldJumps(const std::string& file)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* mesh = reader->GetOutput();
  vtkDataArray* direction = mesh->GetPointData()->GetArray("FieldDirection");
  if (!direction)
  {
    return -1;
  }
  int jumps = 0;
  test::ForEachCellEdge(mesh, [&](vtkIdType i, vtkIdType j) {
    Vec3 a, b;
    direction->GetTuple(i, a.data());
    direction->GetTuple(j, b.data());
    jumps += a.norm() > 0.5 && b.norm() > 0.5 && std::abs(a.dot(b)) < 0.5 * a.norm() * b.norm();
  });
  return jumps;
}
}

// --resolve-zero-lines on a thin plate (a CAD face between perpendicular
// crease lines): the field of the default chain jumps by 90 degrees along its
// zero lines without it, and turns continuously with it.
TEST_F(RapIllusionProgram, ResolveZeroLinesMakesAPlatesFieldContinuous)
{
  test::MeshData plate = test::Cube(24);
  for (Vec3& p : plate.Points)
  {
    p = Vec3(1.0 * p.x(), 0.6 * p.y(), 0.04 * p.z());
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(test::ToPolyData(plate));
  writer->SetFileName((this->Dir + "/plate.vtp").c_str());
  ASSERT_EQ(writer->Write(), 1);
  test::ProgramResult r =
    this->Run("-q plate.vtp --size 480x270 --view -z -o off.png --export off.vtp");
  ASSERT_EQ(r.Status, 0) << r.Err;
  r = this->Run(
    "-q plate.vtp --size 480x270 --view -z --resolve-zero-lines -o on.png --export on.vtp");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const int off = FieldJumps(this->Dir + "/off.vtp"), on = FieldJumps(this->Dir + "/on.vtp");
  std::printf("plate: %d edges jump by over 60 degrees, %d with --resolve-zero-lines\n", off, on);
  EXPECT_GT(off, 50);
  EXPECT_LT(3 * on, off);
  EXPECT_TRUE(this->Exists("on.png"));
}
