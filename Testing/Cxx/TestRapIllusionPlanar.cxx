// rap-illusion on planar fields (.vti and legacy image .vtk): the field's RAP
// texture at the data's aspect ratio, the LIC blend, the LIC alone, and one
// clear line (no file) for what a planar field cannot do.
#include "rapMath.h"
#include "rapProgramFixture.h"
#include "rapTestFields.h"
#include "rapTestImages.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkStructuredPointsWriter.h"
#include "vtkXMLImageDataWriter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

using namespace rap;

namespace
{
constexpr double kPi = rap::Pi;
constexpr double kDegree = kPi / 180.0;

// The flower's band colours (the program's defaults).
const std::array<Colour, 4> kColours = PatternStyle().Colours; // rapPatterns.h

// A 4 x 2 rectangle (129 x 65 points) turning about (2, 1): angle of the
// motion at (x, y).
double Rotation(double x, double y)
{
  return std::atan2(x - 2.0, -(y - 1.0));
}

vtkSmartPointer<vtkImageData> RotatingField(int components)
{
  return test::FieldImage(
    129, 65, 1.0 / 32, 1.0 / 32, components, test::AlongAngle(Rotation, components));
}

class RapIllusionPlanar : public test::ProgramTest
{
protected:
  void WriteVTI(vtkImageData* image, const std::string& name)
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName((this->Dir + "/" + name).c_str());
    ASSERT_EQ(writer->Write(), 1);
  }

  void WriteLegacy(vtkImageData* image, const std::string& name)
  {
    vtkNew<vtkStructuredPointsWriter> writer;
    writer->SetInputData(image);
    writer->SetFileTypeToBinary();
    writer->SetFileName((this->Dir + "/" + name).c_str());
    ASSERT_EQ(writer->Write(), 1);
  }

  // The angle errors of the picture's bricks against angle(x, y) in world
  // coordinates of the extent x extentY rectangle from the origin; modulo pi
  // for line fields. Bricks within 0.3 of the centre (2, 1) are left out.
  std::vector<double> BrickErrors(
    const test::RGBImage& image, double extentX, double extentY, bool lines)
  {
    std::vector<double> errors;
    for (const test::BrickMotion& b : test::DecodeBricks(image, 32.0, kColours))
    {
      const double x = b.X / (image.Width - 1) * extentX, y = b.Y / (image.Height - 1) * extentY;
      if (std::hypot(x - 2.0, y - 1.0) < 0.3)
      {
        continue;
      }
      const double e = test::AngleDifference(b.Decoded.Angle, Rotation(x, y));
      errors.push_back(lines ? std::min(e, kPi - e) : e);
    }
    return errors;
  }
};
} // namespace

TEST_F(RapIllusionPlanar, AVectorFieldGivesItsRAPTextureAtTheDataAspect)
{
  this->WriteVTI(RotatingField(3), "field.vti");
  const test::ProgramResult r =
    this->Run("field.vti --field vectors:Field --size 640x640 --rap-size 32 "
              "-o rap.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  EXPECT_NE(r.Err.find("read a planar image of 129x65x1 points"), std::string::npos) << r.Err;
  const test::RGBImage image = test::ReadPNG(this->Dir + "/rap.png");
  // 4 x 2 fitted into 640 x 640: the width limits, the height is half.
  EXPECT_EQ(image.Width, 640);
  EXPECT_NEAR(image.Height, 320.5, 1.0);
  const std::array<double, 5> bands = test::BandFractions(image, kColours);
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_GT(bands[b], 0.05) << "band " << b;
  }
  // The bricks move with the vectors, sign included.
  const std::vector<double> errors = this->BrickErrors(image, 4.0, 2.0, false);
  ASSERT_GT(errors.size(), 60u);
  EXPECT_LT(test::Median(errors), 5.0 * kDegree);
  EXPECT_LT(*std::max_element(errors.begin(), errors.end()), 45.0 * kDegree);

  // The same field from a legacy image file is the same picture.
  this->WriteLegacy(RotatingField(3), "field.vtk");
  ASSERT_EQ(this
              ->Run("-q field.vtk --field vectors:Field --size 640x640 "
                    "--rap-size 32 -o "
                    "legacy.png")
              .Status,
    0);
  const test::RGBImage legacy = test::ReadPNG(this->Dir + "/legacy.png");
  EXPECT_EQ(legacy.Data, image.Data);
}

TEST_F(RapIllusionPlanar, ActiveVectorsAndTensorsNeedNoFieldOption)
{
  // Without --field, the active vectors (3 components), else the active
  // tensors (9: a line field, symmetry 2 by default).
  this->WriteVTI(RotatingField(9), "lines.vti");
  const test::ProgramResult r = this->Run("-q lines.vti --size 640x640 --rap-size 32 -o l.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const std::vector<double> errors =
    this->BrickErrors(test::ReadPNG(this->Dir + "/l.png"), 4.0, 2.0, true);
  ASSERT_GT(errors.size(), 60u);
  EXPECT_LT(test::Median(errors), 5.0 * kDegree);
}

TEST_F(RapIllusionPlanar, SymmetryTwoDrawsVectorsAsLines)
{
  // 2-component vectors as a line field: along the field modulo pi, and
  // (the sign being free) not simply the vector picture.
  this->WriteVTI(RotatingField(2), "field.vti");
  ASSERT_EQ(this
              ->Run("-q field.vti --field vectors:Field --size 640x640 "
                    "--rap-size 32 -o v.png")
              .Status,
    0);
  const test::ProgramResult r = this->Run("-q field.vti --field vectors:Field --symmetry 2 --size "
                                          "640x640 --rap-size 32 -o s.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const test::RGBImage lines = test::ReadPNG(this->Dir + "/s.png");
  const std::vector<double> errors = this->BrickErrors(lines, 4.0, 2.0, true);
  ASSERT_GT(errors.size(), 60u);
  EXPECT_LT(test::Median(errors), 5.0 * kDegree);
  // A rotation has no consistent line orientation round its centre without
  // turning somewhere: some bricks run against the vectors.
  const std::vector<double> signed_ = this->BrickErrors(lines, 4.0, 2.0, false);
  const long against =
    std::count_if(signed_.begin(), signed_.end(), [](double e) { return e > 0.5 * kPi; });
  EXPECT_GT(against, 0);
}

TEST_F(RapIllusionPlanar, LICAloneAndBlended)
{
  // A uniform field along x: the LIC streaks run along x.
  auto field =
    test::FieldImage(96, 64, 1.0, 1.0, 3, test::AlongAngle([](double, double) { return 0.0; }, 3));
  this->WriteVTI(field, "uniform.vti");
  ASSERT_EQ(this->Run("-q uniform.vti --lic-only --size 480x320 -o lic.png").Status, 0);
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName((this->Dir + "/lic.png").c_str());
  reader->Update();
  vtkImageData* lic = reader->GetOutput();
  int dims[3];
  lic->GetDimensions(dims);
  EXPECT_EQ(dims[0], 480);
  ASSERT_EQ(lic->GetNumberOfScalarComponents(), 1);
  double along = 0.0, across = 0.0;
  for (int y = 1; y < dims[1] - 1; ++y)
  {
    for (int x = 1; x < dims[0] - 1; ++x)
    {
      const double v = lic->GetScalarComponentAsDouble(x, y, 0, 0);
      along += std::abs(lic->GetScalarComponentAsDouble(x + 1, y, 0, 0) - v);
      across += std::abs(lic->GetScalarComponentAsDouble(x, y + 1, 0, 0) - v);
    }
  }
  EXPECT_GT(across, 4.0 * along);

  // The blend keeps the RAPs' bands and streaks them.
  ASSERT_EQ(this->Run("-q uniform.vti --size 480x320 --rap-size 32 -o rap.png").Status, 0);
  ASSERT_EQ(this->Run("-q uniform.vti --lic --size 480x320 --rap-size 32 -o blend.png").Status, 0);
  const test::RGBImage rap = test::ReadPNG(this->Dir + "/rap.png");
  const test::RGBImage blend = test::ReadPNG(this->Dir + "/blend.png");
  ASSERT_EQ(rap.Data.size(), blend.Data.size());
  EXPECT_NE(rap.Data, blend.Data);
  const std::array<double, 5> bands = test::BandFractions(blend, kColours);
  for (int b = 0; b < 4; ++b)
  {
    EXPECT_GT(bands[b], 0.05) << "band " << b;
  }
  std::vector<double> angles;
  for (const test::BrickMotion& b : test::DecodeBricks(blend, 32.0, kColours))
  {
    angles.push_back(test::AngleDifference(b.Decoded.Angle, 0.0));
  }
  ASSERT_GT(angles.size(), 30u);
  EXPECT_LT(test::Median(angles), 5.0 * kDegree);
}

TEST_F(RapIllusionPlanar, AnXZSliceIsDrawnInItsOwnPlane)
{
  // 4 x 2 in x and z, the vectors along +z: the picture's second axis.
  vtkNew<vtkImageData> slice;
  slice->SetDimensions(129, 1, 65);
  slice->SetSpacing(1.0 / 32, 1.0, 1.0 / 32);
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("v");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(slice->GetNumberOfPoints());
  for (vtkIdType i = 0; i < slice->GetNumberOfPoints(); ++i)
  {
    vectors->SetTuple3(i, 0.0, 0.0, 1.0);
  }
  slice->GetPointData()->SetVectors(vectors);
  this->WriteVTI(slice, "xz.vti");
  const test::ProgramResult r = this->Run("-q xz.vti --size 640x640 --rap-size 32 -o xz.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const test::RGBImage image = test::ReadPNG(this->Dir + "/xz.png");
  EXPECT_EQ(image.Width, 640);
  EXPECT_NEAR(image.Height, 320.5, 1.0);
  std::vector<double> angles;
  for (const test::BrickMotion& b : test::DecodeBricks(image, 32.0, kColours))
  {
    angles.push_back(test::AngleDifference(b.Decoded.Angle, 0.5 * kPi));
  }
  ASSERT_GT(angles.size(), 30u);
  EXPECT_LT(test::Median(angles), 5.0 * kDegree);
}

TEST_F(RapIllusionPlanar, WhatAPlanarFieldCannotDoIsOneClearLine)
{
  this->WriteVTI(RotatingField(2), "plane.vti"); // 2 components: never active
  this->ExpectCleanFailure(
    "plane.vti", "field", "has no active vectors or tensors: choose its field with");
  this->ExpectCleanFailure("plane.vti --field vectors:nope", "field",
    "the planar image has no point array 'nope' (point arrays: Field)");
  this->ExpectCleanFailure("plane.vti --field crest", "field", "--field crest needs a surface");
  this->ExpectCleanFailure(
    "plane.vti --field tensors:Field", "field", "has 2 components; tensors need 4");
  this->ExpectCleanFailure(
    "plane.vti --field vectors:Field --symmetry 4", "settings", "cross fields are for surfaces");
  this->ExpectCleanFailure(
    "plane.vti --field vectors:Field --export e.vtp", "options", "a planar field has none", 2);
  this->ExpectCleanFailure("--lic-only", "options", "--lic-only needs a planar field", 2);
  this->WriteVTI(RotatingField(9), "lines.vti");
  this->ExpectCleanFailure("lines.vti --symmetry 1", "settings", "lines have no sign");
  // A NaN in the field: the filter's own words, after its stage.
  auto broken = RotatingField(3);
  broken->GetPointData()->GetArray("Field")->SetComponent(
    100, 0, std::numeric_limits<double>::quiet_NaN());
  this->WriteVTI(broken, "nan.vti");
  this->ExpectCleanFailure("nan.vti", "rap texture",
    "the field array 'Field' holds NaN or infinite "
    "values (first at point 100)");
}

TEST_F(RapIllusionPlanar, OptionsForSurfacesAreIgnoredWithAWarning)
{
  this->WriteVTI(RotatingField(3), "field.vti");
  const test::ProgramResult r =
    this->Run("field.vti --size 320x320 --azimuth 30 --unsharp -o w.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  EXPECT_NE(r.Err.find("rap-illusion: warning: options: --azimuth does not "
                       "apply to a planar "
                       "field; ignored"),
    std::string::npos)
    << r.Err;
  EXPECT_NE(r.Err.find("warning: options: --unsharp does not apply"), std::string::npos) << r.Err;
  EXPECT_TRUE(this->Exists("w.png"));
}
