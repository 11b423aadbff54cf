/**
 * @file    rapXMLFile.h
 * @brief   Checks the compressed blocks of a VTK XML file before VTK 9.1's
 *          XML readers read them.
 *
 * A compressed data array starts with a header of header_type words
 * (UInt32 or UInt64): the number of blocks, the block size, the last block's
 * size and each block's compressed size. vtkXMLDataParser allocates each
 * block as the header says before it reads it, so one damaged word of a
 * 64-bit header asks for terabytes (a std::bad_alloc through VTK) and of a
 * 32-bit one for gigabytes. CheckXMLFile() reads every data array's header
 * (raw or base64, appended or inline) and refuses, with one line that names
 * the array, a header whose blocks do not fit in the file or that declares
 * blocks over 1 GiB (VTK writes 32 KiB). Files without a compressor have no
 * such header and pass.
 */
#ifndef rapXMLFile_h
#define rapXMLFile_h

#include <string>

namespace rap
{
/** true when the file's compressed blocks fit in it; else false and why. */
bool CheckXMLFile(const std::string& path, std::string& error);
}

#endif
