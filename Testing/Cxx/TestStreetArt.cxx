// Street art (vtkRAPStreetArt, rap-illusion --street-art): the anamorphic
// geometry against its closed forms, the ground picture seen again from the
// eye against the eye's own picture (measured misalignment), the painted
// sphere's stretch against the analytic ellipse of its shadow from the eye,
// the decoded motion and the four RAP bands after the projection, the photo
// composite, the PNG's print scale and paper tiles, and the program's
// options. The pictures are written to the build folder to be looked at.
#include "rapMath.h"
#include "rapPatterns.h"
#include "rapProgramFixture.h"
#include "rapScaledPNG.h"
#include "rapStreetArt.h"
#include "rapTestImages.h"
#include "vtkRAPFlowerSource.h"
#include "vtkRAPIllusion.h"
#include "vtkRAPStreetArt.h"

#include "vtkCamera.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace rap;

namespace
{
constexpr double kPi = rap::Pi;

cv::Mat View(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  return cv::Mat(dims[1], dims[0], CV_8UC3, image->GetScalarPointer());
}

void Save(vtkImageData* image, const std::string& name)
{
  test::WritePNG(test::FromImageData(image), std::string(RAP_TEST_OUTPUT_DIR) + "/" + name);
}

// Eye pixels (VTK order) whose ground point lies inside the painting, margin
// ground pixels in from its edges, and margin eye pixels in from the frame.
cv::Mat InsidePainting(const cv::Matx33d& groundToEye, int nx, int ny, cv::Size eye, int margin)
{
  const cv::Matx33d eyeToGround = groundToEye.inv();
  cv::Mat mask(eye, CV_8U, cv::Scalar(0));
  for (int y = margin; y < eye.height - margin; ++y)
  {
    for (int x = margin; x < eye.width - margin; ++x)
    {
      const cv::Vec3d g = eyeToGround * cv::Vec3d(x, y, 1.0);
      const double i = g[0] / g[2], j = g[1] / g[2];
      mask.at<uchar>(y, x) =
        g[2] > 0.0 && i >= margin && i < nx - margin && j >= margin && j < ny - margin ? 255 : 0;
    }
  }
  return mask;
}

struct Misalignment
{
  double Median = 0.0, Max = 0.0, MeanColourError = 0.0;
  int Windows = 0;
};

// Local shifts between two pictures over mask: phase correlation of 48 x 48
// windows that lie wholly inside it and hold a pattern; and the mean RGB
// difference over it.
Misalignment Measure(const cv::Mat& a, const cv::Mat& b, const cv::Mat& mask)
{
  cv::Mat ga, gb;
  cv::cvtColor(a, ga, cv::COLOR_RGB2GRAY);
  cv::cvtColor(b, gb, cv::COLOR_RGB2GRAY);
  ga.convertTo(ga, CV_32F);
  gb.convertTo(gb, CV_32F);
  cv::Mat window;
  const int n = 48;
  cv::createHanningWindow(window, cv::Size(n, n), CV_32F);
  std::vector<double> shifts;
  Misalignment m;
  for (int y = 0; y + n <= a.rows; y += n / 2)
  {
    for (int x = 0; x + n <= a.cols; x += n / 2)
    {
      const cv::Rect r(x, y, n, n);
      if (cv::countNonZero(mask(r)) < n * n)
      {
        continue;
      }
      cv::Scalar mean, deviation;
      cv::meanStdDev(ga(r), mean, deviation);
      if (deviation[0] < 20.0)
      {
        continue;
      }
      const cv::Point2d shift = cv::phaseCorrelate(ga(r), gb(r), window);
      shifts.push_back(std::hypot(shift.x, shift.y));
      m.Max = std::max(m.Max, shifts.back());
    }
  }
  m.Windows = static_cast<int>(shifts.size());
  m.Median = shifts.empty() ? 0.0 : test::Median(shifts);
  cv::Mat difference;
  cv::absdiff(a, b, difference);
  m.MeanColourError = cv::mean(difference, mask)[0] / 3.0 + cv::mean(difference, mask)[1] / 3.0 +
    cv::mean(difference, mask)[2] / 3.0;
  return m;
}

// The flower, painted for the default eye, once for the tests that look at it.
vtkRAPStreetArt* Flower()
{
  static vtkSmartPointer<vtkRAPStreetArt> art;
  if (!art)
  {
    vtkNew<vtkRAPFlowerSource> flower;
    flower->Update();
    art = vtkSmartPointer<vtkRAPStreetArt>::New();
    art->SetInputData(flower->GetOutput());
    art->GetIllusion()->SetImageSize(960, 540);
    art->GetIllusion()->SetRAPSize(32);
    art->SetPixelsPerMetre(200);
    art->Update();
    if (art->GetFailedStage()[0] == '\0')
    {
      Save(art->GetGroundPicture(), "street_flower_ground.png");
      Save(art->GetPreview(), "street_flower_preview.png");
      Save(art->GetEyePicture(), "street_flower_eye.png");
    }
  }
  return art;
}

// A sphere of radius 0.5 with the field "Right" (model +x: around the
// vertical axis, seen from the eye as flowing to the right), painted with a
// plain background so that its painting stands out.
vtkRAPStreetArt* Sphere()
{
  static vtkSmartPointer<vtkRAPStreetArt> art;
  if (!art)
  {
    vtkNew<vtkSphereSource> source;
    source->SetRadius(0.5);
    source->SetThetaResolution(128);
    source->SetPhiResolution(128);
    source->Update();
    vtkPolyData* sphere = source->GetOutput();
    vtkNew<vtkDoubleArray> right;
    right->SetName("Right");
    right->SetNumberOfComponents(3);
    right->SetNumberOfTuples(sphere->GetNumberOfPoints());
    for (vtkIdType i = 0; i < sphere->GetNumberOfPoints(); ++i)
    {
      right->SetTuple3(i, 1.0, 0.0, 0.0);
    }
    sphere->GetPointData()->AddArray(right);
    art = vtkSmartPointer<vtkRAPStreetArt>::New();
    art->SetInputData(sphere);
    vtkRAPIllusion* illusion = art->GetIllusion();
    illusion->SetFieldSource(vtkRAPIllusion::FIELD_VECTORS);
    illusion->SetFieldArrayName("Right");
    illusion->SetSymmetry(1);
    illusion->SetFlowAdjust(false);
    illusion->SetBackgroundFlow(false);
    illusion->SetImageSize(960, 540);
    illusion->SetRAPSize(32);
    art->SetGroundSize(2.0, 4.0);
    art->SetModelSize(0.8);
    art->SetPixelsPerMetre(200);
    art->Update();
    if (art->GetFailedStage()[0] == '\0')
    {
      Save(art->GetGroundPicture(), "street_sphere_ground.png");
      Save(art->GetPreview(), "street_sphere_preview.png");
    }
  }
  return art;
}

cv::Matx33d GroundToEye(vtkRAPStreetArt* art)
{
  double h[9];
  art->GetGroundToEye(h);
  return cv::Matx33d(h);
}

// The extent of the roots of a + 2 b k + c k^2 = 0 (a tangent line's family).
std::pair<double, double> Roots(double a, double b, double c)
{
  const double d = std::sqrt(b * b - a * c);
  const double k0 = (-b - d) / c, k1 = (-b + d) / c;
  return { std::min(k0, k1), std::max(k0, k1) };
}
}

TEST(StreetArtGeometry, APoleIsPaintedAlongTheRayFromTheEye)
{
  // A pole p metres tall standing y0 beyond the centre, seen from h metres
  // up and D back: its top is painted at -D + (y0 + D) h / (h - p).
  StreetScene scene;
  scene.EyeHeight = 1.6;
  scene.EyeDistance = 4.0;
  Eigen::Vector2d g;
  ASSERT_TRUE(scene.Paint(Eigen::Vector3d(0.0, 0.5, 1.0), g));
  EXPECT_NEAR(g.y(), -4.0 + 4.5 * 1.6 / 0.6, 1e-12);
  EXPECT_NEAR(g.x(), 0.0, 1e-12);
  // A pit's floor is painted nearer to the eye than it lies.
  ASSERT_TRUE(scene.Paint(Eigen::Vector3d(0.3, 0.5, -1.0), g));
  EXPECT_NEAR(g.y(), -4.0 + 4.5 * 1.6 / 2.6, 1e-12);
  EXPECT_NEAR(g.x(), 0.3 * 1.6 / 2.6, 1e-12);
  // Nothing at the eye's height can be painted.
  EXPECT_FALSE(scene.Paint(Eigen::Vector3d(0.0, 1.0, 1.6), g));
  // Turning the eye turns the scene: azimuth 90 looks along +x.
  scene.EyeAzimuth = 90.0;
  EXPECT_NEAR((scene.Eye() - Eigen::Vector3d(-4.0, 0.0, 1.6)).norm(), 0.0, 1e-12);
}

TEST(StreetArtGeometry, TheFittedModelIsPaintedInsideTheRectangleAndCentred)
{
  StreetScene scene;
  std::vector<Eigen::Vector3d> box;
  for (int k = 0; k < 8; ++k)
  {
    box.emplace_back(k & 1 ? 1.0 : -1.0, k & 2 ? 3.0 : -3.0, k & 4 ? 0.5 : -0.5);
  }
  for (double base : { 0.0, 0.4, -1.0 })
  {
    ModelPlacement placement;
    double share = 0.0;
    std::string error;
    ASSERT_TRUE(PlaceModel(scene, box, 0.0, base, 0.0, placement, share, error)) << error;
    EXPECT_EQ(share, 1.0);
    const std::array<double, 4> b = PaintedBounds(scene, placement, box);
    // Inside, and touching the 4 % margin on at least one side (the largest fit).
    EXPECT_GE(b[0], -1.0 + 1e-9);
    EXPECT_LE(b[1], 1.0 - 1e-9);
    EXPECT_GE(b[2], -1.5 + 1e-9);
    EXPECT_LE(b[3], 1.5 - 1e-9);
    // 4 % of 2 m and 3 m in from the edges.
    const double slack = std::min({ b[0] + 0.92, 0.92 - b[1], b[2] + 1.38, 1.38 - b[3] });
    EXPECT_LT(std::abs(slack), 1e-3) << "base " << base;
    EXPECT_NEAR(0.5 * (b[2] + b[3]), 0.0, 1e-6) << "centred along the line of sight";
    double lowest = 1e300;
    for (const Eigen::Vector3d& m : box)
    {
      lowest = std::min(lowest, placement.Apply(m).z());
    }
    EXPECT_NEAR(lowest, base, 1e-9);
  }
  // The model's +Y is up and its +Z faces the eye.
  const Eigen::Matrix3d r = ModelRotation(scene, 0.0);
  EXPECT_NEAR((r * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((r * Eigen::Vector3d::UnitZ() + scene.Heading()).norm(), 0.0, 1e-12);
  ModelPlacement placement;
  double share = 0.0;
  std::string error;
  EXPECT_FALSE(PlaceModel(scene, box, 0.0, 1.6, 0.0, placement, share, error));
  EXPECT_NE(error.find("not below the eye"), std::string::npos) << error;
  EXPECT_FALSE(PlaceModel(scene, box, 3.0, 0.0, 0.0, placement, share, error));
  EXPECT_NE(error.find("top"), std::string::npos) << error;
}

TEST(StreetArtPNG, ThePrintScaleAndTheSheets)
{
  // A 10 x 7 picture, each pixel coding its position (row 0 at the bottom).
  std::vector<std::uint8_t> pixels(10 * 7 * 3);
  for (int y = 0; y < 7; ++y)
  {
    for (int x = 0; x < 10; ++x)
    {
      std::uint8_t* p = &pixels[(y * 10 + x) * 3];
      p[0] = static_cast<std::uint8_t>(x * 20);
      p[1] = static_cast<std::uint8_t>(y * 30);
      p[2] = 7;
    }
  }
  const PictureView view{ pixels.data(), 10, 7, 3 };
  std::string error;
  const std::vector<std::uint8_t> png = EncodeScaledPNG(view, 1234.4, error);
  ASSERT_FALSE(png.empty()) << error;
  EXPECT_EQ(ReadPixelsPerMetre(png), 1234.0);
  EXPECT_EQ(ReadPixelsPerMetre(EncodeScaledPNG(view, 0.0, error)), 0.0);
  const std::string path = std::string(RAP_TEST_OUTPUT_DIR) + "/street_png_check.png";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(png.data()),
    static_cast<std::streamsize>(png.size()));
  const test::RGBImage back = test::ReadPNG(path);
  ASSERT_EQ(back.Width, 10);
  ASSERT_EQ(back.Height, 7);
  EXPECT_EQ(std::vector<std::uint8_t>(back.Data.begin(), back.Data.end()), pixels);

  // Sheets of 4 x 3: 3 x 3 of them, row 0 at the top, padded with white.
  const std::vector<PaperTile> tiles = PaperTiles(10, 7, 4, 3);
  ASSERT_EQ(tiles.size(), 9u);
  EXPECT_EQ(tiles[0].Y, 0);
  EXPECT_EQ(tiles[8].X, 8);
  EXPECT_EQ(tiles[8].Y, 6);
  EXPECT_EQ(TileFileName("out/ground.png", tiles[5]), "out/ground_r2_c3.png");
  const std::vector<std::uint8_t> corner = EncodeScaledPNG(view, 8, 6, 4, 3, 50.0, error);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(corner.data()),
    static_cast<std::streamsize>(corner.size()));
  const test::RGBImage sheet = test::ReadPNG(path);
  ASSERT_EQ(sheet.Width, 4);
  ASSERT_EQ(sheet.Height, 3);
  // The sheet's top-left pixel is the picture's (8, 6 from the top) = VTK row 0.
  EXPECT_EQ(sheet.At(0, 2)[0], 160);
  EXPECT_EQ(sheet.At(0, 2)[1], 0);
  EXPECT_EQ(sheet.At(3, 0)[0], 255) << "past the picture: white";
  EXPECT_EQ(sheet.At(2, 2)[2], 255) << "past the picture: white";

  double mm[2];
  ASSERT_TRUE(ParsePaperSize("A4", mm));
  EXPECT_EQ(mm[0], 210.0);
  EXPECT_EQ(mm[1], 297.0);
  ASSERT_TRUE(ParsePaperSize("297x210", mm));
  EXPECT_EQ(mm[0], 297.0);
  EXPECT_FALSE(ParsePaperSize("a9", mm));
  EXPECT_FALSE(ParsePaperSize("0x210", mm));
}

TEST(StreetArt, TheGroundPictureSeenFromTheEyeIsTheEyesPicture)
{
  vtkRAPStreetArt* art = Flower();
  ASSERT_STREQ(art->GetFailedStage(), "") << art->GetLastErrorText();
  int g[3], e[3];
  art->GetGroundPicture()->GetDimensions(g);
  art->GetPreview()->GetDimensions(e);
  EXPECT_EQ(g[0], 400);
  EXPECT_EQ(g[1], 600);
  EXPECT_EQ(e[0], 960);
  EXPECT_EQ(e[1], 540);
  EXPECT_NEAR(art->GetGroundPicture()->GetSpacing()[0], 0.005, 1e-12);
  EXPECT_EQ(art->GetPaintedShare(), 1.0);
  // The preview renders the ground picture on its plane through OpenGL (a
  // textured quad); where the painting is, it must be the eye's picture.
  const cv::Mat mask = InsidePainting(GroundToEye(art), g[0], g[1], cv::Size(e[0], e[1]), 4);
  ASSERT_GT(cv::countNonZero(mask), e[0] * e[1] / 5);
  const Misalignment m = Measure(View(art->GetEyePicture()), View(art->GetPreview()), mask);
  std::printf("reprojection: %d windows, shift median %.3f px, max %.3f px; mean colour error "
              "%.2f of 255\n",
    m.Windows, m.Median, m.Max, m.MeanColourError);
  EXPECT_GT(m.Windows, 40);
  EXPECT_LT(m.Median, 0.35);
  EXPECT_LT(m.Max, 1.5);
  EXPECT_LT(m.MeanColourError, 12.0);
  // Outside the painting the preview is the pavement, not the eye's picture.
  const cv::Vec3b corner = View(art->GetPreview()).at<cv::Vec3b>(e[1] - 1, 0);
  EXPECT_NEAR(corner[0], 92, 2) << "the pavement at the top-left";
  EXPECT_NEAR(corner[2], 87, 2) << "the pavement at the top-left";
}

TEST(StreetArt, ThePaintedSphereIsTheEllipseOfItsShadowFromTheEye)
{
  vtkRAPStreetArt* art = Sphere();
  ASSERT_STREQ(art->GetFailedStage(), "") << art->GetLastErrorText();
  // Where the sphere stands: its centre and radius in ground metres.
  double centre[4] = { 0.0, 0.0, 0.0, 1.0 }, world[4];
  art->GetModelToGround()->MultiplyPoint(centre, world);
  const double radius = 0.4;
  EXPECT_NEAR(world[2], radius, 1e-3) << "standing on the ground";
  // Its painting is the section of the cone of rays from the eye that touch
  // it: ((X - E).a)^2 = cos^2(t) |X - E|^2, a conic C on the ground; its
  // bounding box from the dual conic adj(C) (tangent lines x = k, y = k).
  double eyePos[3];
  art->GetEyeCamera()->GetPosition(eyePos);
  const Eigen::Vector3d eye(eyePos[0], eyePos[1], eyePos[2]);
  const Eigen::Vector3d c(world[0], world[1], world[2]);
  const Eigen::Vector3d axis = (c - eye).normalized();
  const double cos2 = 1.0 - radius * radius / (c - eye).squaredNorm();
  const Eigen::Matrix3d cone = axis * axis.transpose() - cos2 * Eigen::Matrix3d::Identity();
  Eigen::Matrix3d a;
  a << 1, 0, -eye.x(), 0, 1, -eye.y(), 0, 0, -eye.z();
  const Eigen::Matrix3d conic = a.transpose() * cone * a;
  const Eigen::Matrix3d dual = conic.inverse();
  const auto xs = Roots(dual(0, 0), -dual(0, 2), dual(2, 2));
  const auto ys = Roots(dual(1, 1), -dual(1, 2), dual(2, 2));
  const double analytic = (ys.second - ys.first) / (xs.second - xs.first);

  // Measured: the painted pixels (not the grey background) of the ground picture.
  vtkImageData* ground = art->GetGroundPicture();
  int g[3];
  ground->GetDimensions(g);
  const double ppm = art->GetPixelsPerMetre();
  const cv::Mat picture = View(ground);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (int j = 0; j < g[1]; ++j)
  {
    for (int i = 0; i < g[0]; ++i)
    {
      const cv::Vec3b p = picture.at<cv::Vec3b>(j, i);
      if (std::abs(p[0] - 127.5) + std::abs(p[1] - 127.5) + std::abs(p[2] - 127.5) > 30.0)
      {
        const double x = (i + 0.5 - 0.5 * g[0]) / ppm, y = (j + 0.5 - 0.5 * g[1]) / ppm;
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
    }
  }
  const double measured = (y1 - y0) / (x1 - x0);
  std::printf("painted sphere: x %.4f..%.4f (analytic %.4f..%.4f), y %.4f..%.4f (analytic "
              "%.4f..%.4f) m; aspect %.4f, analytic %.4f\n",
    x0, x1, xs.first, xs.second, y0, y1, ys.first, ys.second, measured, analytic);
  // Within about two ground pixels (the eye's pixels are larger than the
  // ground's far away) on each edge, and the aspect within 2 %.
  const double tolerance = 3.0 / ppm + 0.01;
  EXPECT_NEAR(x0, xs.first, tolerance);
  EXPECT_NEAR(x1, xs.second, tolerance);
  EXPECT_NEAR(y0, ys.first, tolerance);
  EXPECT_NEAR(y1, ys.second, tolerance);
  EXPECT_NEAR(measured / analytic, 1.0, 0.02);
  // Seen from above, a painted sphere is far longer than wide (the
  // anamorphic stretch along the view).
  EXPECT_GT(measured, 1.8);
}

TEST(StreetArt, ThePreviewMovesAsTheEyesPictureAndKeepsTheFourBands)
{
  vtkRAPStreetArt* art = Sphere();
  ASSERT_STREQ(art->GetFailedStage(), "") << art->GetLastErrorText();
  const auto& colours = PatternStyle().Colours;
  const test::RGBImage eye = test::FromImageData(art->GetEyePicture());
  const test::RGBImage preview = test::FromImageData(art->GetPreview());
  // The sphere's front, seen head-on in the middle of the eye's picture
  // (its focal point): the field "Right" flows to the right there.
  double focal[3], position[3];
  art->GetEyeCamera()->GetFocalPoint(focal);
  art->GetEyeCamera()->GetPosition(position);
  const int cx = eye.Width / 2, cy = eye.Height / 2, half = 60;
  int compared = 0, agree = 0, right = 0;
  for (int y = cy - 2 * half; y < cy + 2 * half; y += half / 2)
  {
    for (int x = cx - 2 * half; x < cx + 2 * half; x += half / 2)
    {
      const test::Motion a = test::DecodeMotion(eye, x, y, x + half / 2, y + half / 2, colours);
      const test::Motion b =
        test::DecodeMotion(preview, x, y, x + half / 2, y + half / 2, colours);
      if (a.Pairs < 300 || a.Strength < 0.02)
      {
        continue;
      }
      ++compared;
      agree += test::AngleDifference(a.Angle, b.Angle) < 15.0 * kPi / 180.0 ? 1 : 0;
      right += std::abs(b.Angle) < 30.0 * kPi / 180.0 ? 1 : 0;
    }
  }
  std::printf("decoded motion: %d blocks, the preview within 15 degrees of the eye's picture in "
              "%d, to the right in %d\n",
    compared, agree, right);
  EXPECT_GE(compared, 20);
  EXPECT_GE(agree, compared * 9 / 10);
  EXPECT_GE(right, compared * 8 / 10);

  // The four bands survive the projection: in the ground picture and the
  // preview each keeps most of its share of the eye's picture.
  const std::array<double, 5> inEye = test::BandFractions(eye, colours);
  const std::array<double, 5> inPreview = test::BandFractions(preview, colours);
  const std::array<double, 5> onGround =
    test::BandFractions(test::FromImageData(art->GetGroundPicture()), colours);
  for (int b = 0; b < 4; ++b)
  {
    std::printf("band %d: eye %.4f, preview %.4f, ground %.4f\n", b, inEye[b], inPreview[b],
      onGround[b]);
    EXPECT_GT(inEye[b], 0.01) << b;
    EXPECT_NEAR(inPreview[b] / inEye[b], 1.0, 0.25) << "band " << b;
    EXPECT_GT(onGround[b], 0.01) << "band " << b;
  }
  EXPECT_GT(art->GetNarrowestBand(), 1.0);
}

TEST(StreetArt, TooFewPixelsPerMetreAreSaidWithoutRenderingAgain)
{
  vtkRAPStreetArt* art = Sphere();
  ASSERT_STREQ(art->GetFailedStage(), "") << art->GetLastErrorText();
  const vtkMTimeType rendered = art->GetIllusion()->GetOutput()->GetMTime();
  art->SetPixelsPerMetre(10);
  art->Update();
  EXPECT_LT(art->GetNarrowestBand(), 1.0);
  EXPECT_NE(std::string(art->GetWarningText()).find("PixelsPerMetre"), std::string::npos)
    << art->GetWarningText();
  EXPECT_EQ(art->GetIllusion()->GetOutput()->GetMTime(), rendered)
    << "the eye's picture was rendered again for a new ground resolution";
  art->SetPixelsPerMetre(200);
  art->Update();
}

namespace
{
// A uniform grey (90) photo of width x height pixels.
vtkSmartPointer<vtkImageData> GreyPhoto(int width, int height)
{
  auto photo = vtkSmartPointer<vtkImageData>::New();
  photo->SetDimensions(width, height, 1);
  photo->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  View(photo).setTo(cv::Scalar(90, 90, 90));
  return photo;
}

// The ground picture's corners where the eye sees them in its picture, as a
// user marks them in an editor (pixels from the top-left; near-left,
// near-right, far-right, far-left).
std::array<double, 8> EyeCorners(vtkRAPStreetArt* art)
{
  int g[3], e[3];
  art->GetGroundPicture()->GetDimensions(g);
  art->GetPreview()->GetDimensions(e);
  const cv::Matx33d h = GroundToEye(art);
  const double corners[4][2] = { { -0.5, -0.5 }, { g[0] - 0.5, -0.5 }, { g[0] - 0.5, g[1] - 0.5 },
    { -0.5, g[1] - 0.5 } };
  std::array<double, 8> marked;
  for (int k = 0; k < 4; ++k)
  {
    const cv::Vec3d p = h * cv::Vec3d(corners[k][0], corners[k][1], 1.0);
    marked[2 * k] = p[0] / p[2];
    marked[2 * k + 1] = e[1] - 1.0 - p[1] / p[2];
  }
  return marked;
}
}

TEST(StreetArt, ThePaintingLaidIntoAPhotoFromItsFourCorners)
{
  vtkRAPStreetArt* art = Flower();
  ASSERT_STREQ(art->GetFailedStage(), "") << art->GetLastErrorText();
  // A "photo" taken from the eye: the painting's corners where the eye sees them.
  int g[3], e[3];
  art->GetGroundPicture()->GetDimensions(g);
  art->GetPreview()->GetDimensions(e);
  auto photo = GreyPhoto(e[0], e[1]);
  const cv::Matx33d h = GroundToEye(art);
  std::array<double, 8> marked = EyeCorners(art);
  vtkImageData* composite = art->ComposeOnPhoto(photo, marked.data());
  ASSERT_NE(composite, nullptr) << art->GetLastErrorText();
  Save(composite, "street_flower_composite.png");
  const cv::Mat mask = InsidePainting(h, g[0], g[1], cv::Size(e[0], e[1]), 4);
  const Misalignment m = Measure(View(art->GetPreview()), View(composite), mask);
  std::printf("photo composite against the preview: shift median %.3f px, max %.3f px, mean "
              "colour error %.2f\n",
    m.Median, m.Max, m.MeanColourError);
  EXPECT_LT(m.Median, 0.35);
  EXPECT_LT(m.Max, 1.5);
  EXPECT_LT(m.MeanColourError, 8.0);
  EXPECT_EQ(View(composite).at<cv::Vec3b>(e[1] - 1, 0)[0], 90) << "the photo outside";
  // Corners in the wrong order are refused with the reason.
  std::swap(marked[0], marked[2]);
  std::swap(marked[1], marked[3]);
  EXPECT_EQ(art->ComposeOnPhoto(photo, marked.data()), nullptr);
  EXPECT_STREQ(art->GetFailedStage(), "photo");
  EXPECT_NE(std::string(art->GetLastErrorText()).find("near-left"), std::string::npos);
}

// The photo's camera instead of marked corners: the eye's own camera gives
// exactly the marked-corner composite; a photo of twice the size from the
// eye matches the preview; a camera moved to the right sees the painting
// farther left; a camera looking away is refused with the reason.
TEST(StreetArt, ThePaintingLaidIntoAPhotoFromItsCamera)
{
  vtkRAPStreetArt* art = Flower();
  ASSERT_NE(art->GetGroundPicture()->GetNumberOfPoints(), 0); // shared: the last test failed on purpose
  int g[3], e[3];
  art->GetGroundPicture()->GetDimensions(g);
  art->GetPreview()->GetDimensions(e);
  auto photo = GreyPhoto(e[0], e[1]);
  const cv::Matx33d h = GroundToEye(art);
  const std::array<double, 8> marked = EyeCorners(art);
  vtkImageData* cornered = art->ComposeOnPhoto(photo, marked.data());
  ASSERT_NE(cornered, nullptr) << art->GetLastErrorText();
  const cv::Mat fromCorners = View(cornered).clone();
  vtkImageData* fromEye = art->ComposeOnPhotoFromCamera(photo, nullptr);
  ASSERT_NE(fromEye, nullptr) << art->GetLastErrorText();
  EXPECT_EQ(cv::norm(View(fromEye), fromCorners, cv::NORM_INF), 0.0);

  // Twice the eye picture's size, from the eye: halved, it is the preview.
  auto large = GreyPhoto(2 * e[0], 2 * e[1]);
  vtkImageData* twice = art->ComposeOnPhotoFromCamera(large, art->GetEyeCamera());
  ASSERT_NE(twice, nullptr) << art->GetLastErrorText();
  cv::Mat halved;
  cv::resize(View(twice), halved, cv::Size(e[0], e[1]), 0, 0, cv::INTER_AREA);
  const cv::Mat mask = InsidePainting(h, g[0], g[1], cv::Size(e[0], e[1]), 6);
  const Misalignment m = Measure(View(art->GetPreview()), halved, mask);
  std::printf("photo from the eye's camera at twice the size, halved, against the preview: "
              "shift median %.3f px, max %.3f px\n",
    m.Median, m.Max);
  EXPECT_LT(m.Median, 0.5);
  EXPECT_LT(m.Max, 2.0);

  // Half a metre to the right (the eye looks along +y, so +x is its right).
  vtkNew<vtkCamera> right;
  right->DeepCopy(art->GetEyeCamera());
  double position[3], focal[3];
  right->GetPosition(position);
  right->GetFocalPoint(focal);
  position[0] += 0.5;
  focal[0] += 0.5;
  right->SetPosition(position);
  right->SetFocalPoint(focal);
  vtkImageData* moved = art->ComposeOnPhotoFromCamera(photo, right);
  ASSERT_NE(moved, nullptr) << art->GetLastErrorText();
  auto paintedCentreX = [](const cv::Mat& picture) {
    cv::Mat painted;
    cv::inRange(picture, cv::Scalar(90, 90, 90), cv::Scalar(90, 90, 90), painted);
    const cv::Moments mo = cv::moments(255 - painted, true);
    return mo.m10 / mo.m00;
  };
  const double shift = paintedCentreX(View(moved)) - paintedCentreX(fromCorners);
  EXPECT_LT(shift, -0.05 * e[0]) << "the painting moves left in the photo";

  // Looking away from the painting: its corners are behind the camera.
  vtkNew<vtkCamera> away;
  away->DeepCopy(art->GetEyeCamera());
  away->GetPosition(position);
  away->GetFocalPoint(focal);
  for (int k = 0; k < 3; ++k)
  {
    focal[k] = 2.0 * position[k] - focal[k];
  }
  away->SetFocalPoint(focal);
  EXPECT_EQ(art->ComposeOnPhotoFromCamera(photo, away), nullptr);
  EXPECT_STREQ(art->GetFailedStage(), "photo");
  EXPECT_NE(std::string(art->GetLastErrorText()).find("behind"), std::string::npos)
    << art->GetLastErrorText();
}

TEST(StreetArt, SettingsThatCannotWorkAreNamed)
{
  vtkNew<vtkRAPStreetArt> art;
  EXPECT_EQ(art->GetSettingsError(), "");
  art->SetEyeHeight(0.0);
  EXPECT_EQ(art->GetSettingsError().rfind("EyeHeight is 0", 0), 0u) << art->GetSettingsError();
  art->SetEyeHeight(1.6);
  art->SetModelBase(2.0);
  EXPECT_NE(art->GetSettingsError().find("ModelBase"), std::string::npos);
  art->SetModelBase(0.0);
  art->SetGroundSize(2.0, std::nan(""));
  EXPECT_NE(art->GetSettingsError().find("GroundSize (length)"), std::string::npos);
  art->SetGroundSize(100.0, 100.0);
  art->SetPixelsPerMetre(10000.0);
  EXPECT_NE(art->GetSettingsError().find("lower PixelsPerMetre"), std::string::npos);
}

namespace
{
class StreetArtProgram : public test::ProgramTest
{
};
}

TEST_F(StreetArtProgram, WritesTheGroundPictureAtScaleThePreviewAndTheSheets)
{
  const test::ProgramResult r = this->Run("-q --street-art 1.6,4 --ground 2x3 --ppm 100 "
                                          "--size 480x270 -o ground.png --preview preview.png "
                                          "--tiles a1");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const test::RGBImage ground = test::ReadPNG(this->Dir + "/ground.png");
  EXPECT_EQ(ground.Width, 200);
  EXPECT_EQ(ground.Height, 300);
  const std::string bytes = ReadFile(this->Dir + "/ground.png");
  EXPECT_EQ(ReadPixelsPerMetre(std::vector<std::uint8_t>(bytes.begin(), bytes.end())), 100.0);
  const test::RGBImage preview = test::ReadPNG(this->Dir + "/preview.png");
  EXPECT_EQ(preview.Width, 480);
  EXPECT_EQ(preview.Height, 270);
  // A1 (594 x 841 mm) at 100 px/m: 59 x 84 pixel sheets, 4 x 4 of them.
  EXPECT_TRUE(this->Exists("ground_r1_c1.png"));
  EXPECT_TRUE(this->Exists("ground_r4_c4.png"));
  EXPECT_FALSE(this->Exists("ground_r5_c1.png"));
  const test::RGBImage sheet = test::ReadPNG(this->Dir + "/ground_r4_c4.png");
  EXPECT_EQ(sheet.Width, 59);
  EXPECT_EQ(sheet.Height, 84);
  EXPECT_EQ(this->Files().size(), 18u) << "ground, preview and 16 sheets, no temporaries";
}

TEST_F(StreetArtProgram, BadStreetOptionsSayWhichAndWhy)
{
  this->ExpectCleanFailure("--street-art 1.6", "options", "--street-art expects EYE_HEIGHT,DISTANCE", 2);
  this->ExpectCleanFailure("--street-art 1.6,4 --ground 2", "options", "--ground expects WxL", 2);
  this->ExpectCleanFailure("--ppm 100", "options", "--ppm needs --street-art", 2);
  this->ExpectCleanFailure(
    "--street-art 1.6,4 --azimuth 20", "options", "--azimuth does not apply with --street-art", 2);
  this->ExpectCleanFailure("--street-art 1.6,4 --photo site.jpg", "options",
    "--photo, --photo-corners and --composite go together", 2);
  this->ExpectCleanFailure(
    "--street-art 1.6,4 --model-base 2", "options", "--model-base must be below the eye", 2);
  this->ExpectCleanFailure("--street-art 1.6,4 --tiles b5", "options", "--tiles expects", 2);
  this->ExpectCleanFailure("--street-art 1.6,4 --size 160x90 --model-size 1.7", "placement",
    "is not below the eye", 1);
}

// A uniform grey (60) "photo" of the site, written as PNG.
static void WriteGreyPhoto(int width, int height, const std::string& path)
{
  test::RGBImage photo;
  photo.Width = width;
  photo.Height = height;
  photo.Data.assign(static_cast<std::size_t>(width) * height * 3, 60);
  test::WritePNG(photo, path);
}

TEST_F(StreetArtProgram, LaysThePaintingIntoAPhotoFromItsMarkedCorners)
{
  // A grey 320 x 240 "photo"; the painting's corners marked as a trapezoid,
  // near edge at the bottom, as a camera at the eye would see it.
  WriteGreyPhoto(320, 240, this->Dir + "/site.png");
  const std::string corners = "20,220,300,220,230,80,90,80";
  const test::ProgramResult r = this->Run("-q --street-art 1.6,4 --size 320x180 --ppm 50 "
                                          "-o ground.png --photo site.png --photo-corners " +
    corners + " --composite site-painted.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const test::RGBImage composite = test::ReadPNG(this->Dir + "/site-painted.png");
  ASSERT_EQ(composite.Width, 320);
  ASSERT_EQ(composite.Height, 240);
  // Inside the marked corners the painting, outside the photo as it was
  // (rows from the bottom: the photo's row 150 from the top is row 89).
  int painted = 0;
  for (int x = 100; x < 220; ++x)
  {
    const std::uint8_t* p = composite.At(x, 89);
    painted += p[0] != 60 || p[1] != 60 || p[2] != 60 ? 1 : 0;
  }
  EXPECT_GT(painted, 100);
  EXPECT_EQ(composite.At(5, 5)[0], 60);
  EXPECT_EQ(composite.At(160, 230)[0], 60) << "above the far edge";
  // Corners out of order: one line, the reason, no file.
  this->ExpectCleanFailure("--street-art 1.6,4 --size 160x90 --ppm 20 -o g.png --photo site.png "
                           "--photo-corners 300,220,20,220,230,80,90,80 --composite c.png",
    "photo", "near-left, near-right, far-right, far-left");
  this->ExpectCleanFailure("--street-art 1.6,4 --size 160x90 --ppm 20 -o g.png --photo none.png "
                           "--photo-corners " +
      corners + " --composite c.png",
    "read", "no such file");
  const test::ProgramResult help = this->Run("--help");
  for (const char* option : { "--street-art", "--ground", "--ppm", "--eye-azimuth",
         "--model-size", "--model-base", "--model-tilt", "--preview", "--tiles", "--photo",
         "--photo-corners", "--composite" })
  {
    EXPECT_NE(help.Out.find(option), std::string::npos) << option;
  }
}

TEST_F(StreetArtProgram, LaysThePaintingIntoAPhotoFromItsFieldOfView)
{
  // A grey "photo" of the eye picture's size, taken from the eye with the
  // eye's own field of view: the composite is the preview where the painting
  // is (--photo-fov instead of marked corners).
  WriteGreyPhoto(320, 180, this->Dir + "/site.png");
  const test::ProgramResult r = this->Run("-q --street-art 1.6,4 --size 320x180 --ppm 50 "
                                          "-o ground.png --preview preview.png --photo site.png "
                                          "--photo-fov 30 --composite site-painted.png");
  ASSERT_EQ(r.Status, 0) << r.Err;
  const test::RGBImage composite = test::ReadPNG(this->Dir + "/site-painted.png");
  ASSERT_EQ(composite.Width, 320);
  ASSERT_EQ(composite.Height, 180);
  // Pixels the painting changed (the photo is all 60 grey).
  auto paintedPixels = [](const test::RGBImage& picture) {
    int painted = 0;
    for (std::size_t i = 0; i + 2 < picture.Data.size(); i += 3)
    {
      painted += picture.Data[i] == 60 && picture.Data[i + 1] == 60 && picture.Data[i + 2] == 60
        ? 0
        : 1;
    }
    return painted;
  };
  const int painted = paintedPixels(composite);
  EXPECT_GT(painted, 320 * 180 / 10) << "the painting is in the photo";
  EXPECT_LT(painted, 320 * 180 * 9 / 10) << "and the photo around it";
  // A wider field of view shows the painting smaller.
  ASSERT_EQ(this->Run("-q --street-art 1.6,4 --size 320x180 --ppm 50 -o ground.png --photo "
                      "site.png --photo-fov 60 --composite wide.png")
              .Status,
    0);
  EXPECT_LT(paintedPixels(test::ReadPNG(this->Dir + "/wide.png")), 0.5 * painted);
  this->ExpectCleanFailure("--street-art 1.6,4 --size 160x90 --ppm 20 -o g.png --photo site.png "
                           "--photo-corners 20,220,300,220,230,80,90,80 --photo-fov 30 "
                           "--composite c.png",
    "options", "two ways to place the photo", 2);
  this->ExpectCleanFailure("--street-art 1.6,4 --size 160x90 --ppm 20 -o g.png --photo site.png "
                           "--photo-fov 200 --composite c.png",
    "options", "degrees between 1 and 179", 2);
}

TEST(StreetArt, TheModelsUnitsDoNotMatter)
{
  // The same flower in units 1e5 times smaller: vtkRAPIllusion runs it in
  // its unit frame, and the eye's camera must follow it there.
  vtkNew<vtkRAPFlowerSource> flower;
  flower->Update();
  vtkNew<vtkPolyData> tiny;
  tiny->DeepCopy(flower->GetOutput());
  for (vtkIdType i = 0; i < tiny->GetNumberOfPoints(); ++i)
  {
    double p[3];
    tiny->GetPoint(i, p);
    tiny->GetPoints()->SetPoint(i, 1e-5 * p[0], 1e-5 * p[1], 1e-5 * p[2] + 3e-5);
  }
  vtkNew<vtkRAPStreetArt> art;
  art->SetInputData(tiny);
  art->GetIllusion()->SetImageSize(960, 540);
  art->GetIllusion()->SetRAPSize(32);
  art->Update();
  ASSERT_STREQ(art->GetFailedStage(), "") << art->GetLastErrorText();
  // (The photo test may have left a refused composite's error on it.)
  vtkRAPStreetArt* unit = Flower();
  ASSERT_GT(unit->GetGroundPicture()->GetNumberOfPoints(), 0);
  EXPECT_NEAR(art->GetPlacedSize(), unit->GetPlacedSize(), 1e-9);
  cv::Mat difference;
  cv::absdiff(View(art->GetGroundPicture()), View(unit->GetGroundPicture()), difference);
  const cv::Scalar mean = cv::mean(difference);
  std::printf("tiny and unit flower: mean ground picture difference %.3f of 255\n",
    (mean[0] + mean[1] + mean[2]) / 3.0);
  EXPECT_LT((mean[0] + mean[1] + mean[2]) / 3.0, 2.0);
}
