"""Writes the fuzz target's seed corpus: small valid files of every format.

Usage: python3 seeds.py DIR. Each seed is one byte that picks the file type
and content (as FuzzMeshFile.cxx reads it) followed by a file that VTK's
writers made: a triangulated cube and a polyline in every format and flavour
(ASCII, binary), and legacy unstructured-grid and image files.
"""
import os
import sys

from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkImageData, vtkPolyData, vtkTetra, \
    vtkUnstructuredGrid
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkCubeSource
from vtkmodules.vtkIOGeometry import vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkDataSetWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

EXTENSIONS = [".vtp", ".vtk", ".ply", ".obj", ".stl"]


def cube():
    source = vtkCubeSource()
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def polyline():
    points, lines = vtkPoints(), vtkCellArray()
    lines.InsertNextCell(4)
    for i, p in enumerate([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 1)]):
        points.InsertNextPoint(p)
        lines.InsertCellPoint(i)
    data = vtkPolyData()
    data.SetPoints(points)
    data.SetLines(lines)
    return data


def others():
    grid = vtkUnstructuredGrid()
    points = vtkPoints()
    for p in [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        points.InsertNextPoint(p)
    grid.SetPoints(points)
    tetra = vtkTetra()
    for i in range(4):
        tetra.GetPointIds().SetId(i, i)
    grid.InsertNextCell(tetra.GetCellType(), tetra.GetPointIds())
    image = vtkImageData()
    image.SetDimensions(3, 3, 3)
    return [grid, image]


def write(writer, data, path, binary=None):
    writer.SetInputData(data)
    writer.SetFileName(path)
    if binary is not None:
        writer.SetFileTypeToBinary() if binary else writer.SetFileTypeToASCII()
    writer.Write()


def seeds(directory):
    os.makedirs(directory, exist_ok=True)
    count = 0
    for content, data in ((0, cube()), (1, polyline())):
        files = []
        for binary in (False, True):
            xml = vtkXMLPolyDataWriter()
            xml.SetDataMode(xml.Appended if binary else xml.Ascii)
            files.append((".vtp", xml, None))
            files.append((".vtk", vtkDataSetWriter(), binary))
            files.append((".stl", vtkSTLWriter(), binary))
            files.append((".ply", vtkPLYWriter(), binary))
        files.append((".obj", vtkOBJWriter(), None))
        for extension, writer, binary in files:
            if content == 1 and extension in (".stl", ".ply"):
                continue  # these formats hold no lines
            scratch = os.path.join(directory, "scratch" + extension)
            write(writer, data, scratch, binary)
            count += save(directory, scratch, EXTENSIONS.index(extension) + 5 * content, count)
    for data in others():
        scratch = os.path.join(directory, "scratch.vtk")
        write(vtkDataSetWriter(), data, scratch, False)
        count += save(directory, scratch, EXTENSIONS.index(".vtk"), count)
    return count


def save(directory, scratch, selector, count):
    with open(scratch, "rb") as f:
        body = f.read()
    with open(os.path.join(directory, "seed-%02d" % count), "wb") as f:
        f.write(bytes([selector]) + body)
    os.remove(scratch)
    return 1


if __name__ == "__main__":
    print("wrote %d seeds" % seeds(sys.argv[1]))
