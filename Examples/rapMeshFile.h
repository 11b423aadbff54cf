/**
 * @file    rapMeshFile.h
 * @brief   Reads a surface or curves file for rap-illusion: the data, or one
 *          line that says why not; never a crash.
 *
 * ReadMeshFile() reads .vtp (vtkXMLPolyDataReader), .vtk (the legacy reader
 * of the data set type the file declares), .ply, .obj and .stl with VTK's
 * readers, after the checks that VTK 9.1's readers need so that they neither
 * crash nor silently read garbage:
 *  - .ply: the whole file against its header (rapPLYFile.h);
 *  - .obj: every texture coordinate, normal and vertex reference exists
 *    (negative ones counting back from the line), vertex coordinates are
 *    numbers, usemtl names fit vtkOBJReader's 100-character buffer;
 *  - .stl: a binary file is as long as its triangle count says; no NaN or
 *    infinite coordinate (vtkSTLReader's point merging cannot take them);
 *  - .vtk: the version matches the cell layout, METADATA blocks have the
 *    keys they declare, and no header line declares more values than the
 *    file has bytes (vtkDataReader allocates them first); the legacy reader
 *    reports short or damaged data only through VTK's object-less warnings,
 *    which are collected and refused. And as it still crashes or hangs on
 *    damage nothing here foresees, it runs in a child process that sends the
 *    data back as VTK XML: a crash or a hang (past 10 s + 1 s per MB) is
 *    then a refusal that says so.
 * Then what was read is checked: every cell refers to existing points, every
 * point and cell array has one tuple per point (cell), and no point that a
 * polygon (for curves: a line) uses has a NaN or infinite coordinate; points
 * no cell uses may hold anything. Data sets other than polygonal data are
 * turned into their surface (vtkDataSetSurfaceFilter) after the same checks.
 * A surface needs polygons or strips, curves need polylines.
 *
 * The readers' warnings are returned, one line each. rap-illusion and its
 * fuzz target (Testing/Fuzz) both call it.
 */
#ifndef rapMeshFile_h
#define rapMeshFile_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

namespace rap
{

enum class MeshContent
{
  Surface, ///< polygons or triangle strips
  Curves   ///< polylines
};

struct MeshFile
{
  vtkSmartPointer<vtkPolyData> Mesh; ///< nullptr when the file cannot be used
  std::string Error;                 ///< why, one line
  std::vector<std::string> Warnings; ///< what the readers warned about
};

MeshFile ReadMeshFile(const std::string& path, MeshContent content);

} // namespace rap

#endif
