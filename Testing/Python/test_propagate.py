"""vtkTensorFieldPropagate from Python, and the propagate_curves.py example (no display)."""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import vtkrap
from vtkmodules.vtkCommonDataModel import vtkPlane
from vtkmodules.vtkFiltersCore import vtkCutter, vtkStripper
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

EXAMPLE = os.path.join(os.environ.get("RAP_EXAMPLES_DIR", ""), "propagate_curves.py")


def ridge(source):
    plane = vtkPlane()
    plane.SetNormal(0.0, 1.0, 0.0)  # the ridges of the petals at 0 and 180 degrees
    cutter = vtkCutter()
    cutter.SetInputConnection(source.GetOutputPort())
    cutter.SetCutFunction(plane)
    stripper = vtkStripper()
    stripper.SetInputConnection(cutter.GetOutputPort())
    return stripper


class TensorFieldPropagate(unittest.TestCase):
    def test_curves_in_a_pipeline(self):
        flower = vtkrap.vtkRAPFlowerSource()
        flower.SetThetaResolution(24)
        flower.SetPhiResolution(48)
        propagate = vtkrap.vtkTensorFieldPropagate()
        propagate.SetInputConnection(flower.GetOutputPort())
        curves = ridge(flower)  # kept: a port does not keep its producer alive
        propagate.SetCurvesConnection(curves.GetOutputPort())
        propagate.Update()
        mesh = propagate.GetOutput()
        self.assertEqual(mesh.GetNumberOfPoints(), flower.GetOutput().GetNumberOfPoints())
        self.assertGreater(propagate.GetNumberOfConstrainedPoints(), 10)
        directions = mesh.GetPointData().GetArray("FieldDirection")
        self.assertEqual(mesh.GetPointData().GetArray("FieldTensor").GetNumberOfComponents(), 9)
        for i in range(0, mesh.GetNumberOfPoints(), 37):
            self.assertAlmostEqual(math.sqrt(sum(c * c for c in directions.GetTuple3(i))), 1.0)
        index = mesh.GetCellData().GetArray("SingularityIndex")
        # Poincare-Hopf on the genus-0 flower: 2, in units of 1/2.
        self.assertEqual(sum(index.GetValue(c) for c in range(index.GetNumberOfTuples())), 4)
        self.assertIsNotNone(mesh.GetPointData().GetArray("PetalDirection"))  # passed through

    def test_bad_input_is_an_error_not_a_crash(self):
        errors = []
        propagate = vtkrap.vtkTensorFieldPropagate()
        propagate.AddObserver("ErrorEvent", lambda obj, event: errors.append(event))
        flower = vtkrap.vtkRAPFlowerSource()
        propagate.SetInputConnection(flower.GetOutputPort())
        propagate.SetFallbackToNone()
        propagate.Update()
        self.assertEqual(propagate.GetOutput().GetNumberOfPoints(), 0)
        self.assertTrue(errors)

    def test_example_writes_a_vtp(self):
        with tempfile.TemporaryDirectory() as folder:
            path = os.path.join(folder, "flower.vtp")
            done = subprocess.run([sys.executable, EXAMPLE, "-o", path, "--petals", "6"],
                                  capture_output=True, text=True, check=False)
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertIn("singularity indices sum to 2", done.stdout)
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(path)
            reader.Update()
            mesh = reader.GetOutput()
            self.assertGreater(mesh.GetNumberOfPoints(), 1000)
            for name in ("FieldTensor", "FieldDirection", "FieldMagnitude"):
                self.assertIsNotNone(mesh.GetPointData().GetArray(name), name)
            self.assertIsNotNone(mesh.GetCellData().GetArray("SingularityIndex"))


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
