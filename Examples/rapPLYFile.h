/**
 * @file    rapPLYFile.h
 * @brief   Checks a PLY file before VTK 9.1's vtkPLYReader reads it.
 *
 * vtkPLYReader trusts the file: a binary body shorter than its header
 * declares, an ASCII line with fewer values than the header's properties, a
 * face index past the last vertex, a face element without "vertex_indices"
 * or a vertex element without x, y and z make it read or free memory it does
 * not own. CheckPLYFile() walks the header and the whole body as that reader
 * will (one ASCII line per element, lines of at most 4095 characters, face
 * lists of at most 255 corners) and refuses anything it could not read, with
 * one line that says where. A vertex whose coordinates are NaN or infinite
 * is refused only when a face uses it (points no face uses are ignored).
 */
#ifndef rapPLYFile_h
#define rapPLYFile_h

#include <string>

namespace rap
{
/** true when vtkPLYReader can read the file at path safely; else false and why. */
bool CheckPLYFile(const std::string& path, std::string& error);

/**
 * A word of a damaged file as a message can show it: bytes outside printable
 * ASCII as \xNN, at most 40 characters (then "...").
 */
std::string PrintableWord(const std::string& word);
}

#endif
