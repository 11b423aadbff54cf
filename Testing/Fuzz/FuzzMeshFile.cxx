// libFuzzer target for rap-illusion's input path: the bytes of a mesh file
// through rap::ReadMeshFile, the reading and checks the program itself uses.
// The first byte picks the file type (.vtp .vtk .ply .obj .stl) and whether
// a surface or curves are wanted; the rest is the file. A crash, a sanitizer
// report, a leak or a hang is a finding; a refusal is the expected answer.
#include "rapMeshFile.h"
#include "rapMessageObserver.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace
{
std::string Scratch(const char* extension)
{
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/rap-fuzz-" + std::to_string(getpid()) +
    extension;
}
}

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  rap::SilenceVTKOutput();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  static const char* const kExtensions[5] = { ".vtp", ".vtk", ".ply", ".obj", ".stl" };
  const std::string path = Scratch(kExtensions[data[0] % 5]);
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file)
  {
    return 0;
  }
  std::fwrite(data + 1, 1, size - 1, file);
  std::fclose(file);
  const rap::MeshContent content =
    (data[0] / 5) % 2 == 0 ? rap::MeshContent::Surface : rap::MeshContent::Curves;
  const rap::MeshFile mesh = rap::ReadMeshFile(path, content);
  // Whatever comes back is usable or says why not: never both, never neither.
  if (!mesh.Mesh == mesh.Error.empty())
  {
    std::abort();
  }
  std::remove(path.c_str());
  return 0;
}
