"""Bad input from Python: VTK errors with the real reason, never a crash.

Short arrays and cells past the last point for vtkFlowAdjust and
vtkRAPMapper; settings, memory, failing stages and warnings of
vtkRAPIllusion. No numpy.
"""
import math
import sys
import unittest

import vtkrap
from vtkmodules.vtkCommonCore import vtkCommand, vtkDoubleArray, vtkIntArray, vtkObject
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals, vtkTriangleFilter
from vtkmodules.vtkRenderingCore import vtkActor, vtkCamera, vtkRenderWindow, vtkRenderer
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401 (the OpenGL classes)


class Messages:
    """Collects the error and warning texts an object raises."""

    def __init__(self, obj):
        self.errors, self.warnings = [], []
        obj.AddObserver(vtkCommand.ErrorEvent, self._error)
        obj.AddObserver(vtkCommand.WarningEvent, self._warning)

    def _error(self, obj, event, text=None):
        self.errors.append(text or "")

    def _warning(self, obj, event, text=None):
        self.warnings.append(text or "")

    _error.CallDataType = 'string0'
    _warning.CallDataType = 'string0'


def flower():
    source = vtkrap.vtkRAPFlowerSource()
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def array(name, components, tuples, value=0.0, cls=vtkDoubleArray):
    a = cls()
    a.SetName(name)
    a.SetNumberOfComponents(components)
    a.SetNumberOfTuples(tuples)
    a.Fill(value)
    return a


class FlowAdjustInput(unittest.TestCase):
    def adjust(self, mesh):
        camera = vtkCamera()
        camera.SetPosition(0, 0, 5)
        adjust = vtkrap.vtkFlowAdjust()
        adjust.SetInputData(mesh)
        adjust.SetCamera(camera)
        messages = Messages(adjust)
        adjust.Update()
        return adjust, messages

    def oriented(self, points=None, regions=None, slices=None):
        mesh = flower()
        n, c = mesh.GetNumberOfPoints(), mesh.GetNumberOfCells()
        mesh.GetPointData().AddArray(array("RAPDirection", 3, n if points is None else points, 1.0))
        region = array("RegionId", 1, c if regions is None else regions, cls=vtkIntArray)
        for i in range(region.GetNumberOfTuples()):
            region.SetValue(i, i % 2)
        mesh.GetCellData().AddArray(region)
        mesh.GetCellData().AddArray(array("RAPSlice", 1, c if slices is None else slices, 3.0))
        return mesh

    def test_well_formed_input_runs(self):
        adjust, messages = self.adjust(self.oriented())
        self.assertEqual(messages.errors, [])
        self.assertEqual(adjust.GetNumberOfRegions(), 2)

    def test_short_direction_array(self):
        adjust, messages = self.adjust(self.oriented(points=10))
        self.assertEqual(len(messages.errors), 1)
        self.assertIn("point array 'RAPDirection' has 10 tuples for", messages.errors[0])
        self.assertEqual(adjust.GetOutput().GetNumberOfPoints(), 0)

    def test_short_slice_and_region_arrays(self):
        for kwargs, name in (({"slices": 7}, "RAPSlice"), ({"regions": 3}, "RegionId")):
            adjust, messages = self.adjust(self.oriented(**kwargs))
            self.assertEqual(len(messages.errors), 1, name)
            self.assertIn("cell array '%s' has" % name, messages.errors[0])
            self.assertEqual(adjust.GetOutput().GetNumberOfPoints(), 0)

    def test_cell_past_the_last_point(self):
        mesh = self.oriented()
        mesh.GetPolys().InsertNextCell(3, [0, 1, mesh.GetNumberOfPoints() + 5])
        mesh.GetCellData().GetArray("RegionId").InsertNextValue(0)
        mesh.GetCellData().GetArray("RAPSlice").InsertNextValue(0)
        adjust, messages = self.adjust(mesh)
        self.assertEqual(len(messages.errors), 1)
        self.assertIn("refers to point %d" % (mesh.GetNumberOfPoints() + 5), messages.errors[0])


class MapperInput(unittest.TestCase):
    def render(self, mesh):
        mapper = vtkrap.vtkRAPMapper()
        mapper.SetInputData(mesh)
        messages = Messages(mapper)
        actor = vtkActor()
        actor.SetMapper(mapper)
        renderer = vtkRenderer()
        renderer.AddActor(actor)
        window = vtkRenderWindow()
        window.SetOffScreenRendering(1)
        window.SetSize(64, 64)
        window.AddRenderer(renderer)
        window.Render()
        window.Finalize()
        return mapper, messages

    def test_cell_past_the_last_point(self):
        mesh = flower()
        past = mesh.GetNumberOfPoints()
        mesh.GetPolys().InsertNextCell(3, [0, 1, past])
        mapper, messages = self.render(mesh)
        self.assertEqual(len(messages.errors), 1, messages.errors)
        self.assertIn("refers to point %d, but the mesh has %d points" % (past, past),
                      messages.errors[0])
        self.assertEqual(mapper.GetNumberOfRenderedTriangles(), 0)

    def test_short_arrays_are_left_out(self):
        mesh = flower()
        mesh.GetPointData().AddArray(array("RAPDirection", 3, 4, 1.0))
        mesh.GetCellData().AddArray(array("RAPCornerCoordinates", 6, 2))
        mapper, messages = self.render(mesh)
        self.assertTrue(any("'RAPCornerCoordinates' has 2 tuples" in e for e in messages.errors))
        self.assertTrue(any("'RAPDirection' has 4 tuples" in e for e in messages.errors))
        # The surface is still drawn, in the neutral colour.
        self.assertGreater(mapper.GetNumberOfRenderedTriangles(), 1000)


class IllusionInput(unittest.TestCase):
    def illusion(self, mesh=None, **settings):
        illusion = vtkrap.vtkRAPIllusion()
        illusion.SetInputData(flower() if mesh is None else mesh)
        illusion.SetImageSize(96, 64)
        for name, value in settings.items():
            getattr(illusion, "Set" + name)(value)
        messages = Messages(illusion)
        illusion.Update()
        return illusion, messages

    def test_nan_camera_settings_are_refused(self):
        for name in ("Azimuth", "Elevation", "Zoom"):
            illusion, messages = self.illusion(**{name: float("nan")})
            self.assertEqual(illusion.GetFailedStage(), "settings")
            self.assertIn("is nan; it must be a finite number", illusion.GetLastErrorText())
            self.assertEqual(len(messages.errors), 1)
            self.assertEqual(illusion.GetOutput().GetNumberOfPoints(), 0)

    def test_a_picture_larger_than_the_memory_limit(self):
        illusion, _ = self.illusion(MemoryLimit=0.1)
        self.assertEqual(illusion.GetFailedStage(), "settings")
        self.assertIn("96x64 picture needs about", illusion.GetLastErrorText())
        self.assertIn("are allowed (MemoryLimit)", illusion.GetLastErrorText())
        self.assertGreater(illusion.EstimatePictureBytes(), 96 * 64 * 60)

    def tensor_mesh(self):
        mesh = flower()
        tensors = array("T", 9, mesh.GetNumberOfPoints())
        for i in range(mesh.GetNumberOfPoints()):
            tensors.SetComponent(i, 0, 1.0)
        mesh.GetPointData().AddArray(tensors)
        return mesh

    def test_a_failing_stage_and_its_reason(self):
        illusion, messages = self.illusion(self.tensor_mesh(), FieldSource=1,
                                           FieldArrayName="T", Symmetry=1)
        self.assertEqual(illusion.GetFailedStage(), "orient")
        self.assertIn("holds tensors, whose lines have no sign", illusion.GetLastErrorText())
        self.assertEqual(len(messages.errors), 1)
        self.assertIn("orient: point array 'T' holds tensors", messages.errors[0])

    def test_without_warning_display_the_stage_still_fails_clearly(self):
        vtkObject.GlobalWarningDisplayOff()
        try:
            illusion, _ = self.illusion(self.tensor_mesh(), FieldSource=1,
                                        FieldArrayName="T", Symmetry=1)
        finally:
            vtkObject.GlobalWarningDisplayOn()
        self.assertEqual(illusion.GetFailedStage(), "orient")
        self.assertIn("vtkRAPOrient failed without a message (VTK's warning display is off)",
                      illusion.GetLastErrorText())

    def test_a_field_normal_to_the_surface_warns(self):
        mesh = flower()
        normals = vtkPolyDataNormals()
        normals.SetInputData(mesh)
        normals.SplittingOff()
        normals.Update()
        n = normals.GetOutput().GetPointData().GetNormals()
        n.SetName("N")
        mesh.GetPointData().AddArray(n)
        illusion, messages = self.illusion(mesh, FieldSource=0, FieldArrayName="N", Symmetry=1)
        self.assertEqual(illusion.GetFailedStage(), "")
        self.assertIn("field: the vectors 'N' are normal to the surface", illusion.GetWarningText())
        self.assertTrue(any("the vectors 'N' are normal" in w for w in messages.warnings))

    def test_a_cell_past_the_last_point(self):
        mesh = flower()
        mesh.GetPolys().InsertNextCell(3, [0, 1, 10 ** 6])
        illusion, _ = self.illusion(mesh)
        self.assertEqual(illusion.GetFailedStage(), "input")
        self.assertIn("refers to point 1000000", illusion.GetLastErrorText())


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
