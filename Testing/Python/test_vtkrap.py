"""The vtkrap package under Debian's python3: import, and filters in a VTK pipeline."""
import sys
import unittest

import vtkrap
from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand
from vtkmodules.vtkFiltersCore import vtkTriangleFilter


class VtkrapPackage(unittest.TestCase):
    def test_exports_the_wrapped_classes(self):
        for name in ("vtkRAPFlowerSource", "vtkRAPPatternSource", "vtkRAPMapper",
                     "vtkRAPIllusion", "vtkRAPOrient", "vtkPrincipalCurvatures",
                     "vtkCrestLines", "vtkTensorFieldPropagate", "vtkFlowAdjust",
                     "vtkRAPInteractiveView", "vtkRAPArrays"):
            self.assertIn(name, vtkrap.__all__)
            self.assertTrue(hasattr(vtkrap, name))

    def test_flower_in_a_pipeline(self):
        flower = vtkrap.vtkRAPFlowerSource()
        flower.SetNumberOfPetals(6)
        triangles = vtkTriangleFilter()
        triangles.SetInputConnection(flower.GetOutputPort())
        triangles.Update()
        mesh = triangles.GetOutput()
        nt, np = flower.GetThetaResolution(), flower.GetPhiResolution()
        self.assertEqual(mesh.GetNumberOfPoints(), (nt - 1) * np + 2)
        self.assertEqual(mesh.GetNumberOfPolys(), 2 * np * (nt - 1))
        self.assertEqual(mesh.GetPointData().GetArray("PetalDirection").GetNumberOfComponents(), 3)

    def test_pattern_source(self):
        patterns = vtkrap.vtkRAPPatternSource()
        patterns.SetResolution(16)
        patterns.SetPatternTypeToCircle()
        patterns.Update()
        self.assertEqual(patterns.GetOutput().GetDimensions(), (16, 16, 36))

    def test_illusion_renders_a_picture(self):
        flower = vtkrap.vtkRAPFlowerSource()
        illusion = vtkrap.vtkRAPIllusion()
        illusion.SetInputConnection(flower.GetOutputPort())
        self.assertEqual(illusion.GetFieldSource(), vtkrap.vtkRAPIllusion.FIELD_CREST)
        # Big enough for a few RAPs (48 pixels) across each petal.
        illusion.SetImageSize(640, 360)
        stages = []
        illusion.AddObserver(vtkCommand.ProgressEvent,
                             lambda obj, event: stages.append(obj.GetProgressText()))
        illusion.Update()
        self.assertEqual(illusion.GetLastErrorText(), "")
        self.assertEqual(illusion.GetOutput().GetDimensions(), (640, 360, 1))
        for stage in ("crest lines", "propagate", "orient", "render"):
            self.assertIn(stage, stages)
        self.assertGreater(illusion.GetNumberOfCurves(), 10)
        mesh = illusion.GetProcessedMesh()
        # The arrays of the stage contract, by the contract's names and places.
        contract = vtkrap.vtkRAPArrays
        for array in (contract.FIELD_TENSOR, contract.RAP_DIRECTION, contract.RAP_SIGN,
                      contract.RAP_CORNER_COORDINATES, contract.RAP_SLICE, contract.REGION_ID,
                      contract.RAP_MOTION, contract.FLOW_REVERSED):
            name = contract.GetName(array)
            data = (mesh.GetPointData() if contract.GetAssociation(array) == 0
                    else mesh.GetCellData())
            found = data.GetArray(name)
            self.assertIsNotNone(found, name)
            self.assertGreaterEqual(found.GetNumberOfComponents(),
                                    contract.GetMinimumNumberOfComponents(array))
            self.assertLessEqual(found.GetNumberOfComponents(),
                                 contract.GetMaximumNumberOfComponents(array))
        # What the picture achieves, after Update: the shape cue along the crests.
        self.assertGreater(illusion.GetVisibleCurveLength(), 100.0)
        self.assertGreaterEqual(illusion.GetOppositeShare(), 0.8)
        self.assertGreaterEqual(illusion.GetOppositeShare(), illusion.GetUnadjustedOppositeShare())
        self.assertLessEqual(illusion.GetOppositeShare() + illusion.GetAlignedShare(), 1.0)
        self.assertGreater(illusion.GetNumberOfRegions(), 1)
        names = [illusion.GetStageName(i) for i in range(illusion.GetNumberOfStages())]
        self.assertEqual(names[-2:], ["render", "enhance"])
        self.assertIn("flow adjust", names)
        self.assertIn("view", names)
        # The camera: chosen (the flower faces +Z, so it is seen along -Z),
        # kept with the processed mesh, settable by name.
        self.assertEqual(illusion.GetView(), vtkrap.vtkRAPIllusion.VIEW_AUTO)
        self.assertAlmostEqual(illusion.GetViewDirection()[2], -1.0, places=6)
        self.assertAlmostEqual(illusion.GetCamera().GetDirectionOfProjection()[2], -1.0, places=6)
        self.assertEqual(mesh.GetFieldData().GetArray("RAPCamera").GetNumberOfValues(), 10)
        self.assertTrue(illusion.SetViewByName("+x"))
        self.assertEqual(vtkrap.vtkRAPIllusion.GetViewName(illusion.GetView()), "+x")
        self.assertFalse(illusion.SetViewByName("top"))
        self.assertEqual(illusion.GetUsedSymmetry(), 2)
        self.assertTrue(all(illusion.GetStageSeconds(i) >= 0.0
                            for i in range(illusion.GetNumberOfStages())))

    def test_stages_read_renamed_arrays_through_set_input_array_to_process(self):
        # Propagate -> orient on the flower with its field under another name,
        # chosen by SetInputArrayToProcess from Python: the same tiles as with
        # the default name; a wrong-shaped array is one error naming the stage.
        contract = vtkrap.vtkRAPArrays
        flower = vtkrap.vtkRAPFlowerSource()
        flower.SetThetaResolution(16)
        flower.SetPhiResolution(32)
        flower.OutputTrianglesOn()
        propagate = vtkrap.vtkTensorFieldPropagate()
        propagate.SetInputConnection(flower.GetOutputPort())
        propagate.SetInputArrayToProcess(0, 0, 0, 0, "PetalDirection")
        propagate.Update()
        field = propagate.GetOutput()
        renamed = field.NewInstance()
        renamed.ShallowCopy(field)
        tensor = renamed.GetPointData().GetArray(contract.GetName(contract.FIELD_TENSOR))
        copy = tensor.NewInstance()
        copy.DeepCopy(tensor)
        copy.SetName("Stress")
        renamed.GetPointData().RemoveArray(contract.GetName(contract.FIELD_TENSOR))
        renamed.GetPointData().RemoveArray(contract.GetName(contract.FIELD_DIRECTION))
        renamed.GetPointData().AddArray(copy)
        outputs = []
        for data, name in ((field, None), (renamed, "Stress")):
            orient = vtkrap.vtkRAPOrient()
            orient.SetInputData(data)
            orient.SetRAPSize(0.2)
            if name:
                orient.SetInputArrayToProcess(0, 0, 0, 0, name)
            orient.Update()
            outputs.append(orient.GetOutput())
        self.assertGreater(outputs[0].GetNumberOfCells(), 0)
        for array in (contract.RAP_SLICE, contract.RAP_CORNER_COORDINATES, contract.REGION_ID):
            a = outputs[0].GetCellData().GetArray(contract.GetName(array))
            b = outputs[1].GetCellData().GetArray(contract.GetName(array))
            self.assertEqual([a.GetValue(i) for i in range(a.GetNumberOfValues())],
                             [b.GetValue(i) for i in range(b.GetNumberOfValues())])
        # vtkFlowAdjust with its region array renamed to a 3-component one.
        adjust = vtkrap.vtkFlowAdjust()
        adjust.SetInputData(outputs[0])
        adjust.SetInputArrayToProcess(vtkrap.vtkFlowAdjust.REGION_INPUT, 0, 0, 1,
                                      contract.GetName(contract.RAP_MOTION))
        errors = []

        @calldata_type(VTK_STRING)
        def on_error(obj, event, text):
            errors.append(text)

        adjust.AddObserver(vtkCommand.ErrorEvent, on_error)
        # Errors reach observers only while the global display is on (another
        # test turns it off).
        shown = adjust.GetGlobalWarningDisplay()
        adjust.GlobalWarningDisplayOn()
        adjust.Update()
        adjust.SetGlobalWarningDisplay(shown)
        self.assertEqual(len(errors), 1)
        self.assertIn("vtkFlowAdjust: cell array 'RAPMotion' has 3 components; expected 1 "
                      "(input array 0, RegionId)", errors[0])
        self.assertEqual(adjust.GetOutput().GetNumberOfPoints(), 0)
        self.assertEqual(contract.GetInputArrayName(adjust, 0), "RAPMotion")

    def test_bad_array_name_is_an_error_not_a_crash(self):
        flower = vtkrap.vtkRAPFlowerSource()
        illusion = vtkrap.vtkRAPIllusion()
        illusion.SetInputConnection(flower.GetOutputPort())
        illusion.SetFieldSource(vtkrap.vtkRAPIllusion.FIELD_VECTORS)
        illusion.SetFieldArrayName("Nope")
        illusion.SetImageSize(64, 64)
        illusion.GlobalWarningDisplayOff()
        illusion.Update()
        self.assertIn("no point array 'Nope'", illusion.GetLastErrorText())


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
