"""The image filters from Python: the documented defaults, a pipeline on a
2-component field chosen by name, and bad input as an error with an empty
output (no numpy, no display)."""
import math
import unittest

import vtkrap
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand, vtkFloatArray
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkImageData


def field(nx, ny, angle, spacing=(1.0, 1.0)):
    image = vtkImageData()
    image.SetDimensions(nx, ny, 1)
    image.SetSpacing(spacing[0], spacing[1], 1.0)
    values = vtkFloatArray()
    values.SetName("Flow")
    values.SetNumberOfComponents(2)
    values.SetNumberOfTuples(nx * ny)
    for i in range(nx * ny):
        values.SetTuple2(i, math.cos(angle), math.sin(angle))
    image.GetPointData().AddArray(values)
    return image


def collect_errors(algorithm):
    """The list that algorithm's error messages will be appended to."""
    messages = []

    @calldata_type(VTK_STRING)
    def on_error(caller, event, text):
        messages.append(text)

    algorithm.AddObserver(vtkCommand.ErrorEvent, on_error)
    return messages


class ImageFilters(unittest.TestCase):
    def test_defaults(self):
        texture = vtkrap.vtkImageRAPTexture()
        self.assertEqual(texture.GetRAPSize(), 32.0)
        self.assertEqual(texture.GetNumberOfDirections(), 72)
        self.assertEqual(texture.GetPatternType(), vtkrap.vtkRAPPatternSource.QUAD)
        self.assertEqual(texture.GetOutputScale(), 1.0)
        self.assertFalse(texture.GetOutputAlpha())
        self.assertEqual(texture.GetLightColor(), (209 / 255.0, 211 / 255.0, 18 / 255.0))
        lic = vtkrap.vtkImageLIC()
        self.assertEqual(lic.GetHalfLength(), 10)
        self.assertEqual(lic.GetContrastMode(), vtkrap.vtkImageLIC.STRETCH)
        self.assertEqual(vtkrap.vtkImageRAPLICBlend().GetBlend(), 0.4)
        flow = vtkrap.vtkImageBackgroundFlow()
        self.assertEqual(flow.GetCoarsening(), 8)
        self.assertEqual(flow.GetPatternSource().GetDarkColor(), (210 / 255.0, 75 / 255.0, 60 / 255.0))
        self.assertEqual(vtkrap.vtkImageDepthUnsharpMask().GetStandardDeviation(), 12.0)
        self.assertEqual(vtkrap.vtkImageGoochTone().GetGoochAngle(), 35.0)

    def test_pipeline_on_a_named_field(self):
        image = field(60, 40, 0.3, spacing=(0.5, 1.0))
        texture = vtkrap.vtkImageRAPTexture()
        texture.SetInputData(image)
        texture.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "Flow")
        texture.SetRAPSize(10)
        lic = vtkrap.vtkImageLIC()
        lic.SetInputData(image)
        lic.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "Flow")
        blend = vtkrap.vtkImageRAPLICBlend()
        blend.SetInputConnection(texture.GetOutputPort())
        blend.SetLICConnection(lic.GetOutputPort())
        blend.Update()
        out = blend.GetOutput()
        # Spacing (0.5, 1): square pixels of 0.5 over the same 29.5 x 39 rectangle.
        self.assertEqual(out.GetDimensions(), (60, 79, 1))
        self.assertEqual(out.GetBounds(), image.GetBounds())
        self.assertEqual(out.GetPointData().GetScalars().GetNumberOfComponents(), 3)
        self.assertEqual(lic.GetOutput().GetPointData().GetScalars().GetName(), "LIC")

    def test_bad_input_is_an_error_and_an_empty_output(self):
        for image, reason in ((field(1, 1, 0.0), "at least 2 x 2"),
                              (field(8, 8, 0.0, spacing=(0.0, 1.0)), "is not positive"),
                              (vtkImageData(), "empty")):
            for algorithm in (vtkrap.vtkImageRAPTexture(), vtkrap.vtkImageLIC()):
                errors = collect_errors(algorithm)
                algorithm.SetInputData(image)
                algorithm.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS,
                                                 "Flow")
                algorithm.Update()
                text = "".join(errors)
                self.assertIn(algorithm.GetClassName(), text)
                self.assertIn(reason, text)
                self.assertEqual(algorithm.GetOutput().GetNumberOfPoints(), 0)


if __name__ == "__main__":
    unittest.main()
