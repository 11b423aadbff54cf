#include "rapXMLFile.h"

#include <vtksys/Base64.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

namespace
{
constexpr std::uint64_t kLargestBlock = std::uint64_t(1) << 30;

// The value of attribute name in the tag text, or "" when it has none.
std::string Attribute(const std::string& tag, const std::string& name)
{
  const std::string key = " " + name + "=\"";
  const size_t at = tag.find(key);
  if (at == std::string::npos)
  {
    return std::string();
  }
  const size_t from = at + key.size();
  const size_t to = tag.find('"', from);
  return to == std::string::npos ? std::string() : tag.substr(from, to - from);
}

// The tag that starts at `at` (up to its '>'), or "" when it does not end.
std::string Tag(const std::string& text, size_t at)
{
  const size_t end = text.find('>', at);
  return end == std::string::npos ? std::string() : text.substr(at, end - at);
}

// The compressed data's bytes from `at`: raw, or decoded from base64 text
// (whose bytes 3k..3k+2 are its characters 4k..4k+3).
class Bytes
{
public:
  Bytes(const std::string& text, size_t at, size_t end, bool base64)
    : Text(text)
    , At(at)
    , End(end)
    , Base64(base64)
  {
  }

  // How many bytes there are from the start.
  std::uint64_t Size() const
  {
    const std::uint64_t chars = this->End > this->At ? this->End - this->At : 0;
    return this->Base64 ? chars / 4 * 3 : chars;
  }

  // n bytes from byte `from` into out; false when the data ends first.
  bool Read(std::uint64_t from, std::uint64_t n, std::vector<unsigned char>& out) const
  {
    if (from + n > this->Size())
    {
      return false;
    }
    out.resize(static_cast<size_t>(n));
    if (n == 0)
    {
      return true;
    }
    if (!this->Base64)
    {
      std::memcpy(out.data(), this->Text.data() + this->At + from, static_cast<size_t>(n));
      return true;
    }
    // Whole groups of three bytes, from the group that holds `from`.
    const std::uint64_t first = from / 3, last = (from + n + 2) / 3;
    std::vector<unsigned char> decoded(static_cast<size_t>(3 * (last - first)));
    const auto* chars =
      reinterpret_cast<const unsigned char*>(this->Text.data() + this->At + 4 * first);
    const size_t got = vtksysBase64_Decode(chars, 0, decoded.data(), 4 * (last - first));
    if (got < from - 3 * first + n)
    {
      return false;
    }
    std::memcpy(out.data(), decoded.data() + (from - 3 * first), static_cast<size_t>(n));
    return true;
  }

private:
  const std::string& Text;
  size_t At, End;
  bool Base64;
};

std::uint64_t Word(const std::vector<unsigned char>& bytes, size_t k, int size, bool big)
{
  std::uint64_t value = 0;
  for (int b = 0; b < size; ++b)
  {
    const int shift = 8 * (big ? size - 1 - b : b);
    value |= std::uint64_t(bytes[k * size + b]) << shift;
  }
  return value;
}

// The header of one compressed array at byte `from` of data; "" when it fits.
std::string CheckHeader(const Bytes& data, std::uint64_t from, int word, bool big)
{
  std::vector<unsigned char> bytes;
  if (!data.Read(from, 3 * word, bytes))
  {
    return "its compressed header lies past the end of the file";
  }
  const std::uint64_t blocks = Word(bytes, 0, word, big);
  const std::uint64_t blockSize = Word(bytes, 1, word, big);
  const std::uint64_t lastSize = Word(bytes, 2, word, big);
  const std::uint64_t left = data.Size() - from - 3 * word;
  if (blocks > left / word)
  {
    return "its header declares " + std::to_string(blocks) + " compressed blocks, more than the " +
      std::to_string(left) + " bytes after it can describe";
  }
  // VTK's parser finds a block by dividing by the block size once the sizes
  // add up to any data (an arithmetic exception, found by fuzzing), and
  // takes the last block's size as it comes.
  if (blocks > 0 && blockSize == 0)
  {
    return "its header declares " + std::to_string(blocks) + " compressed blocks of 0 bytes";
  }
  if (blocks == 0 && lastSize != 0)
  {
    return "its header declares a last block of " + std::to_string(lastSize) +
           " bytes but no blocks";
  }
  if (lastSize > blockSize)
  {
    return "its header declares a last block of " + std::to_string(lastSize) +
           " bytes, larger than its blocks (" + std::to_string(blockSize) + " bytes)";
  }
  if (blockSize > kLargestBlock || lastSize > kLargestBlock)
  {
    return "its header declares blocks of " + std::to_string(std::max(blockSize, lastSize)) +
      " bytes (more than 1 GiB)";
  }
  if (!data.Read(from + 3 * word, blocks * word, bytes))
  {
    return "its compressed header lies past the end of the file";
  }
  std::uint64_t compressed = 0;
  for (std::uint64_t b = 0; b < blocks; ++b)
  {
    compressed += std::min(Word(bytes, static_cast<size_t>(b), word, big), left + 1);
  }
  if (compressed > left - blocks * word)
  {
    return "its header declares " + std::to_string(compressed) + " compressed bytes, but the " +
      "file holds " + std::to_string(left - blocks * word) + " after it";
  }
  return std::string();
}
}

namespace rap
{
bool CheckXMLFile(const std::string& path, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t root = text.find("<VTKFile");
  const std::string file = root == std::string::npos ? std::string() : Tag(text, root);
  if (Attribute(file, "compressor").empty())
  {
    return true; // no block headers; VTK's reader checks the rest
  }
  const int word = Attribute(file, "header_type") == "UInt64" ? 8 : 4;
  const bool big = Attribute(file, "byte_order") == "BigEndian";
  // The appended data: after the '_' that follows its tag, up to its end tag.
  size_t appended = text.find("<AppendedData");
  const bool appendedBase64 =
    appended != std::string::npos && Attribute(Tag(text, appended), "encoding") != "raw";
  size_t appendedEnd = text.size();
  if (appended != std::string::npos)
  {
    appended = text.find('_', appended);
    appended = appended == std::string::npos ? text.size() : appended + 1;
    const size_t close = text.rfind("</AppendedData>");
    appendedEnd = close != std::string::npos && close > appended ? close : text.size();
  }
  for (size_t at = text.find("<DataArray"); at != std::string::npos && at < appended;
       at = text.find("<DataArray", at + 1))
  {
    const std::string tag = Tag(text, at);
    const std::string format = Attribute(tag, "format");
    std::string why;
    if (format == "appended" && appended != std::string::npos)
    {
      const unsigned long long offset = std::strtoull(Attribute(tag, "offset").c_str(), nullptr, 10);
      why = CheckHeader(Bytes(text, appended, appendedEnd, appendedBase64),
        appendedBase64 ? offset / 4 * 3 : offset, word, big);
    }
    else if (format == "binary")
    {
      size_t from = at + tag.size() + 1;
      while (from < text.size() && std::isspace(static_cast<unsigned char>(text[from])))
      {
        ++from;
      }
      const size_t to = text.find('<', from);
      why = CheckHeader(Bytes(text, from, to == std::string::npos ? text.size() : to, true), 0,
        word, big);
    }
    if (!why.empty())
    {
      const std::string name = Attribute(tag, "Name");
      error = "cannot read '" + path + "': the data array '" + (name.empty() ? "(unnamed)" : name) +
        "' is damaged: " + why;
      return false;
    }
  }
  return true;
}
}
