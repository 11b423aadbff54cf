#include "rapPLYFile.h"

#include <vtksys/SystemTools.hxx>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace
{
// vtkPLY reads a line into a fixed buffer of 4096 characters and splits
// longer ones; stay clear of that.
constexpr size_t kLongestLine = 4000;
// vtkPLYReader keeps a face's corner count in an unsigned char.
constexpr double kMostCorners = 255;

struct Type
{
  const char* Name;
  int Size;
  bool Integer;
};
const Type kTypes[] = { { "char", 1, true }, { "int8", 1, true }, { "uchar", 1, true },
  { "uint8", 1, true }, { "short", 2, true }, { "int16", 2, true }, { "ushort", 2, true },
  { "uint16", 2, true }, { "int", 4, true }, { "int32", 4, true }, { "uint", 4, true },
  { "uint32", 4, true }, { "float", 4, false }, { "float32", 4, false }, { "double", 8, false },
  { "float64", 8, false } };

const Type* FindType(const std::string& name)
{
  for (const Type& t : kTypes)
  {
    if (name == t.Name)
    {
      return &t;
    }
  }
  return nullptr;
}

struct Property
{
  std::string Name;
  const Type* Value = nullptr;
  const Type* Count = nullptr; // lists only
};

struct Element
{
  std::string Name;
  long long Count = 0;
  std::vector<Property> Properties;
  const Property* Find(const std::string& name) const
  {
    for (const Property& p : this->Properties)
    {
      if (p.Name == name)
      {
        return &p;
      }
    }
    return nullptr;
  }
};

struct Header
{
  bool Ascii = true;
  bool BigEndian = false;
  std::vector<Element> Elements;
  size_t BodyStart = 0;
  long long Lines = 0; // header lines, for the data's line numbers
};

// Space, tab and carriage return separate words; a NUL byte does not (it
// stays in its word, which then is no number: vtkPLY's C strings end there).
bool Separates(char c)
{
  return c == ' ' || c == '\t' || c == '\r';
}

std::vector<std::string> Words(const std::string& line)
{
  std::vector<std::string> words;
  size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && Separates(line[i]))
    {
      ++i;
    }
    const size_t start = i;
    while (i < line.size() && !Separates(line[i]))
    {
      ++i;
    }
    if (i > start)
    {
      words.push_back(line.substr(start, i - start));
    }
  }
  return words;
}

bool ParseCount(const std::string& word, long long& count)
{
  char* end = nullptr;
  count = std::strtoll(word.c_str(), &end, 10);
  return !word.empty() && end == word.c_str() + word.size() && count >= 0 &&
    count <= 2147483647LL;
}

// One header line (after "ply" and the format line).
bool HeaderLine(const std::vector<std::string>& w, Header& header, std::string& error)
{
  if (w[0] == "comment" || w[0] == "obj_info")
  {
    return true;
  }
  if (w[0] == "element")
  {
    Element e;
    if (w.size() != 3 || !ParseCount(w[2], e.Count))
    {
      error = "an element line is not 'element NAME COUNT'";
      return false;
    }
    e.Name = w[1];
    header.Elements.push_back(e);
    return true;
  }
  if (w[0] != "property")
  {
    error = "the header has an unknown line '" + rap::PrintableWord(w[0]) + " ...'";
    return false;
  }
  if (header.Elements.empty())
  {
    error = "the header has a property before any element";
    return false;
  }
  Property p;
  const bool list = w.size() == 5 && w[1] == "list";
  if (list)
  {
    p.Count = FindType(w[2]);
    p.Value = FindType(w[3]);
    p.Name = w[4];
  }
  else if (w.size() == 3)
  {
    p.Value = FindType(w[1]);
    p.Name = w[2];
  }
  if (!p.Value || (list && (!p.Count || !p.Count->Integer)) || (!list && w.size() != 3))
  {
    error = "the header has a property line it cannot use: '";
    for (const std::string& word : w)
    {
      error += (&word == &w[0] ? "" : " ") + rap::PrintableWord(word);
    }
    error += "'";
    return false;
  }
  header.Elements.back().Properties.push_back(p);
  return true;
}

bool ReadHeader(const std::string& data, Header& header, std::string& error)
{
  size_t at = 0;
  for (int number = 1;; ++number)
  {
    const size_t end = data.find('\n', at);
    if (end == std::string::npos)
    {
      error = "the header has no end_header line";
      return false;
    }
    const std::string line = data.substr(at, end - at);
    at = end + 1;
    const std::vector<std::string> w = Words(line);
    if (line.size() > kLongestLine || line.find('\0') != std::string::npos)
    {
      error = "header line " + std::to_string(number) +
        (line.size() > kLongestLine ? " is too long" : " holds a NUL byte");
      return false;
    }
    if (number == 1 && (w.size() != 1 || w[0] != "ply"))
    {
      error = "it does not start with 'ply'";
      return false;
    }
    if (number == 1 || w.empty())
    {
      continue;
    }
    if (number == 2)
    {
      const bool known = w.size() == 3 && w[0] == "format" &&
        (w[1] == "ascii" || w[1] == "binary_little_endian" || w[1] == "binary_big_endian");
      if (!known)
      {
        error = "line 2 is not 'format ascii|binary_little_endian|binary_big_endian 1.0'";
        return false;
      }
      header.Ascii = w[1] == "ascii";
      header.BigEndian = w[1] == "binary_big_endian";
      continue;
    }
    if (w[0] == "end_header")
    {
      header.BodyStart = at;
      header.Lines = number;
      return true;
    }
    if (!HeaderLine(w, header, error))
    {
      return false;
    }
  }
}

// What vtkPLYReader needs from the header.
bool CheckElements(const Header& header, std::string& error)
{
  const Element* vertex = nullptr;
  const Element* face = nullptr;
  for (const Element& e : header.Elements)
  {
    const Element*& slot = e.Name == "vertex" ? vertex : face;
    if (e.Name != "vertex" && e.Name != "face")
    {
      continue;
    }
    if (slot)
    {
      error = "the header declares two '" + e.Name + "' elements";
      return false;
    }
    slot = &e;
  }
  for (const char* axis : { "x", "y", "z" })
  {
    const Property* p = vertex ? vertex->Find(axis) : nullptr;
    if (!p || p->Count)
    {
      error = std::string("the vertex element has no scalar property '") + axis + "'";
      return false;
    }
  }
  const Property* indices = face ? face->Find("vertex_indices") : nullptr;
  if (face && (!indices || !indices->Count || !indices->Value->Integer))
  {
    error = "the face element has no integer list property 'vertex_indices'";
    return false;
  }
  return true;
}

// The body's values in file order, binary or one ASCII line per element.
class Body
{
public:
  Body(const std::string& data, const Header& header)
    : Data(data)
    , At(header.BodyStart)
    , Ascii(header.Ascii)
    , Swap(header.BigEndian)
    , Line(header.Lines)
  {
  }

  // Starts the next element instance (an ASCII line).
  bool Begin(std::string& error)
  {
    if (!this->Ascii)
    {
      return true;
    }
    if (this->At >= this->Data.size())
    {
      error = "the file ends early";
      return false;
    }
    size_t end = this->Data.find('\n', this->At);
    end = end == std::string::npos ? this->Data.size() : end;
    ++this->Line;
    if (end - this->At > kLongestLine)
    {
      error = "line " + std::to_string(this->Line) + " is too long";
      return false;
    }
    this->Words = ::Words(this->Data.substr(this->At, end - this->At));
    this->Word = 0;
    this->At = end + 1;
    return true;
  }

  bool Next(const Type& type, double& value, std::string& error)
  {
    return this->Ascii ? this->NextWord(type, value, error) : this->NextBytes(type, value, error);
  }

  // Bytes (binary) or lines (ASCII) not read yet: a lower bound on what
  // the remaining elements can take.
  double Left() const { return static_cast<double>(this->Data.size() - std::min(this->At, this->Data.size())); }
  bool IsAscii() const { return this->Ascii; }
  size_t Size() const { return this->Data.size(); }
  // Where the reader is, for messages.
  std::string Where() const
  {
    return this->Ascii ? " (line " + std::to_string(this->Line) + ")" : std::string();
  }

private:
  bool NextWord(const Type& type, double& value, std::string& error)
  {
    if (this->Word >= this->Words.size())
    {
      error = "line " + std::to_string(this->Line) + " has " +
        std::to_string(this->Words.size()) + " values, fewer than the header's properties need";
      return false;
    }
    const std::string& word = this->Words[this->Word++];
    char* end = nullptr;
    value = type.Integer ? static_cast<double>(std::strtoll(word.c_str(), &end, 10))
                         : std::strtod(word.c_str(), &end);
    // The whole word: vtkPLY reads C strings, which a NUL byte would cut.
    if (end != word.c_str() + word.size())
    {
      error = "line " + std::to_string(this->Line) + " has '" + rap::PrintableWord(word) +
        "' where a" + (type.Integer ? "n integer" : " number") + " belongs";
      return false;
    }
    return true;
  }

  bool NextBytes(const Type& type, double& value, std::string& error)
  {
    if (this->At + type.Size > this->Data.size())
    {
      error = "the file ends after " + std::to_string(this->Data.size()) + " bytes";
      return false;
    }
    unsigned char b[8];
    std::memcpy(b, this->Data.data() + this->At, type.Size);
    this->At += type.Size;
    const std::uint16_t one = 1;
    const bool littleHost = *reinterpret_cast<const unsigned char*>(&one) == 1;
    if (this->Swap == littleHost)
    {
      std::reverse(b, b + type.Size);
    }
    value = Decode(type, b);
    return true;
  }

  static double Decode(const Type& type, const unsigned char* b)
  {
    const std::string name = type.Name;
    auto as = [b](auto v) {
      std::memcpy(&v, b, sizeof v);
      return static_cast<double>(v);
    };
    if (name == "char" || name == "int8") return as(std::int8_t());
    if (name == "uchar" || name == "uint8") return as(std::uint8_t());
    if (name == "short" || name == "int16") return as(std::int16_t());
    if (name == "ushort" || name == "uint16") return as(std::uint16_t());
    if (name == "int" || name == "int32") return as(std::int32_t());
    if (name == "uint" || name == "uint32") return as(std::uint32_t());
    if (name == "float" || name == "float32") return as(float());
    return as(double());
  }

  const std::string& Data;
  size_t At;
  bool Ascii;
  bool Swap;
  long long Line = 0;
  std::vector<std::string> Words;
  size_t Word = 0;
};
}

namespace
{
// Fewest bytes (binary) or characters (ASCII: a value and a line break) one
// instance of e takes.
double SmallestInstance(const Element& e, bool ascii)
{
  if (ascii)
  {
    return e.Properties.empty() ? 1.0 : 2.0;
  }
  double bytes = 0.0;
  for (const Property& p : e.Properties)
  {
    bytes += p.Count ? p.Count->Size : p.Value->Size;
  }
  return bytes;
}

bool CheckSizes(const Header& header, double bodySize, std::string& error)
{
  double needed = 0.0;
  for (const Element& e : header.Elements)
  {
    needed += static_cast<double>(e.Count) * SmallestInstance(e, header.Ascii);
    if (needed > bodySize)
    {
      const std::string unit = header.Ascii ? " characters" : " bytes";
      char numbers[128];
      std::snprintf(numbers, sizeof numbers, "%.0f%s of data, and %.0f", needed, unit.c_str(),
        bodySize);
      error = "the file is too short for its header: the elements up to its " +
        std::to_string(e.Count) + " '" + e.Name + "' elements need at least " + numbers +
        " follow the header";
      return false;
    }
  }
  return true;
}

// A value read from the file, for a message (it may not fit an integer type).
std::string Whole(double value)
{
  char text[48];
  std::snprintf(text, sizeof text, "%.0f", value);
  return text;
}

// What the body says about vertices: which have NaN coordinates, which
// faces use.
struct VertexUse
{
  long long Count = 0;
  std::vector<char> NonFinite, Used;
};

bool ReadList(Body& body, const Element& e, const Property& p, long long instance,
  VertexUse& vertices, std::string& error)
{
  double n = 0.0;
  if (!body.Next(*p.Count, n, error))
  {
    error += ", in " + e.Name + " " + std::to_string(instance) + " of " + std::to_string(e.Count);
    return false;
  }
  const bool corners = e.Name == "face" && p.Name == "vertex_indices";
  if (n < 0.0 || (corners && n > kMostCorners))
  {
    error = e.Name + " " + std::to_string(instance) + body.Where() + " has a list of " +
      Whole(n) + " values in '" + p.Name + "'" +
      (n < 0.0 ? "" : "; VTK's PLY reader keeps at most 255 corners");
    return false;
  }
  // An ASCII line holds at most kLongestLine values, a binary body its bytes.
  if (body.IsAscii() ? n > static_cast<double>(kLongestLine) : n * p.Value->Size > body.Left())
  {
    error = body.IsAscii() ? e.Name + " " + std::to_string(instance) + body.Where() +
        " has a list of " + Whole(n) + " values in '" + p.Name + "', more than a line holds"
                           : "the file ends after " + std::to_string(body.Size()) +
        " bytes, inside " + e.Name + " " + std::to_string(instance) + " of " +
        std::to_string(e.Count);
    return false;
  }
  for (long long k = 0; k < static_cast<long long>(n); ++k)
  {
    double value = 0.0;
    if (!body.Next(*p.Value, value, error))
    {
      error += ", in " + e.Name + " " + std::to_string(instance) + " of " + std::to_string(e.Count);
      return false;
    }
    if (corners && !(value >= 0.0 && value < static_cast<double>(vertices.Count)))
    {
      error = "face " + std::to_string(instance) + body.Where() + " refers to vertex " +
        Whole(value) + ", but the file has " +
        std::to_string(vertices.Count) + " vertices";
      return false;
    }
    if (corners)
    {
      vertices.Used[static_cast<size_t>(value)] = 1;
    }
  }
  return true;
}

bool ReadElement(Body& body, const Element& e, VertexUse& vertices, std::string& error)
{
  const bool vertex = e.Name == "vertex";
  for (long long i = 0; i < e.Count; ++i)
  {
    if (!body.Begin(error))
    {
      error += " in " + e.Name + " " + std::to_string(i) + " of " + std::to_string(e.Count);
      return false;
    }
    for (const Property& p : e.Properties)
    {
      double value = 0.0;
      if (p.Count)
      {
        if (!ReadList(body, e, p, i, vertices, error))
        {
          return false;
        }
        continue;
      }
      if (!body.Next(*p.Value, value, error))
      {
        error += ", in " + e.Name + " " + std::to_string(i) + " of " + std::to_string(e.Count);
        return false;
      }
      if (vertex && (p.Name == "x" || p.Name == "y" || p.Name == "z") && !std::isfinite(value))
      {
        vertices.NonFinite[static_cast<size_t>(i)] = 1;
      }
    }
  }
  return true;
}
}

namespace rap
{
std::string PrintableWord(const std::string& word)
{
  std::string shown;
  for (const char c : word.substr(0, 40))
  {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f)
    {
      shown += c;
      continue;
    }
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\x%02x", u);
    shown += escaped;
  }
  return word.size() > 40 ? shown + "..." : shown;
}

bool CheckPLYFile(const std::string& path, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  std::string data(static_cast<size_t>(vtksys::SystemTools::FileLength(path)), '\0');
  in.read(&data[0], static_cast<std::streamsize>(data.size()));
  data.resize(static_cast<size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  Header header;
  std::string why;
  bool ok = ReadHeader(data, header, why) && CheckElements(header, why) &&
    CheckSizes(header, static_cast<double>(data.size() - header.BodyStart), why);
  VertexUse vertices;
  if (ok)
  {
    for (const Element& e : header.Elements)
    {
      vertices.Count = e.Name == "vertex" ? e.Count : vertices.Count;
    }
    vertices.NonFinite.assign(static_cast<size_t>(vertices.Count), 0);
    vertices.Used.assign(static_cast<size_t>(vertices.Count), 0);
    Body body(data, header);
    for (const Element& e : header.Elements)
    {
      ok = ok && ReadElement(body, e, vertices, why);
    }
  }
  for (long long v = 0; ok && v < vertices.Count; ++v)
  {
    if (vertices.NonFinite[v] && vertices.Used[v])
    {
      why = "vertex " + std::to_string(v) + " has a NaN or infinite coordinate, and a face uses it";
      ok = false;
    }
  }
  if (!ok)
  {
    error = "'" + path + "' is not a PLY file VTK can read: " + why;
  }
  return ok;
}
}
