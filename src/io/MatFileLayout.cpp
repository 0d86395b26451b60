#include "io/MatFileLayout.h"

#include "io/RigLogError.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <vector>

namespace rotortwin::io
{
namespace
{

// Data types of level-5 data elements (MAT-File Format, table 1-1).
constexpr std::uint32_t kMiInt32 = 5;
constexpr std::uint32_t kMiUInt32 = 6;
constexpr std::uint32_t kMiMatrix = 14;
constexpr std::uint32_t kMiCompressed = 15;

/// Bytes per value of a level-5 data type; 0 for types that hold no plain values.
std::size_t bytesPerValue(std::uint32_t type)
{
  switch (type)
  {
    case 1:  // miINT8
    case 2:  // miUINT8
    case 16: // miUTF8
      return 1;
    case 3:  // miINT16
    case 4:  // miUINT16
    case 17: // miUTF16
      return 2;
    case 5:  // miINT32
    case 6:  // miUINT32
    case 7:  // miSINGLE
    case 18: // miUTF32
      return 4;
    case 9:  // miDOUBLE
    case 12: // miINT64
    case 13: // miUINT64
      return 8;
    default:
      return 0;
  }
}

/// Array classes whose data is plain numbers (mxDOUBLE_CLASS 6 ... mxUINT64_CLASS 15): their
/// real part must hold one value per element. (Text may be stored as UTF-8, whose byte count
/// is not the character count; it never becomes a channel.)
bool hasPlainData(std::uint32_t arrayClass)
{
  return arrayClass >= 6 && arrayClass <= 15;
}

class ByteOrder
{
public:
  explicit ByteOrder(bool swap)
    : m_swap(swap)
  {
  }
  std::uint32_t u32(const unsigned char* p) const
  {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return m_swap ? __builtin_bswap32(v) : v;
  }
  std::uint16_t u16(const unsigned char* p) const
  {
    std::uint16_t v;
    std::memcpy(&v, p, 2);
    return m_swap ? __builtin_bswap16(v) : v;
  }
  std::uint64_t u64(const unsigned char* p) const
  {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    return m_swap ? __builtin_bswap64(v) : v;
  }

private:
  bool m_swap;
};

/// A level-5 data element tag: type, byte count, where its data starts and where the next
/// element starts (relative to the buffer the tag was read from).
struct Tag
{
  std::uint32_t type = 0;
  std::uint64_t bytes = 0;
  std::uint64_t dataAt = 0;
  std::uint64_t next = 0;
};

/// The tag at `at` in `buf` (of `size` bytes), or nullopt when the buffer ends inside it.
/// `padded`: whether the data is padded to 8 bytes (every element but miCOMPRESSED).
std::optional<Tag> readTag(const unsigned char* buf,
                           std::uint64_t size,
                           std::uint64_t at,
                           const ByteOrder& order)
{
  if (at + 4 > size)
    return std::nullopt;
  const std::uint32_t first = order.u32(buf + at);
  Tag t;
  if ((first >> 16) != 0)
  {
    // Small data element: type in the low, byte count in the high 16 bits, data in 4 bytes.
    t.type = first & 0xffffu;
    t.bytes = first >> 16;
    t.dataAt = at + 4;
    t.next = at + 8;
    return t;
  }
  if (at + 8 > size)
    return std::nullopt;
  t.type = first;
  t.bytes = order.u32(buf + at + 4);
  t.dataAt = at + 8;
  const std::uint64_t padded =
    t.type == kMiCompressed ? t.bytes : (t.bytes + 7) / 8 * 8; // compressed data is not padded
  t.next = t.dataAt + padded;
  return t;
}

/// What the head of a matrix element says about itself.
struct MatrixHead
{
  std::string name;
  std::uint32_t arrayClass = 0;
  bool complex = false;
  std::uint64_t values = 1; // product of the dimensions
  std::string dimsText;
};

class MatLayoutChecker
{
public:
  MatLayoutChecker(const std::string& path, std::uint64_t fileBytes)
    : m_path(path)
    , m_fileBytes(fileBytes)
    , m_in(path, std::ios::binary)
  {
    if (!m_in)
      throw RigLogError(path, "cannot open file");
  }

  /// Reads `n` bytes at `offset` (n bytes must be in the file).
  std::vector<unsigned char> readAt(std::uint64_t offset, std::uint64_t n)
  {
    std::vector<unsigned char> buf(static_cast<std::size_t>(n));
    m_in.clear();
    m_in.seekg(static_cast<std::streamoff>(offset));
    m_in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(n));
    if (static_cast<std::uint64_t>(m_in.gcount()) != n)
      throw RigLogError(m_path, "read error", at(offset));
    return buf;
  }

  void run()
  {
    if (m_fileBytes < 128)
    {
      const auto head = readAt(0, m_fileBytes);
      if (m_fileBytes >= 6 && std::memcmp(head.data(), "MATLAB", 6) == 0)
        truncated(0, "the file ends inside its 128-byte MATLAB header (the file was cut short)");
      checkLevel4();
      return;
    }
    const auto header = readAt(0, 128);
    const bool im = header[126] == 'I' && header[127] == 'M';
    const bool mi = header[126] == 'M' && header[127] == 'I';
    if (!im && !mi)
    {
      checkLevel4();
      return;
    }
    const ByteOrder order(mi);
    const std::uint16_t version = order.u16(header.data() + 124);
    if (version == 0x0200)
      checkHdf5();
    else if (version == 0x0100)
      checkLevel5(order);
    else
    {
      // matio reads any other version as a level-4 file, taking the text header for matrix
      // headers: found by fuzz_mat, a 2.4 KB file with version 0 made it allocate and clear
      // about 1.4 GB before failing.
      char text[8];
      std::snprintf(text, sizeof text, "0x%04x", static_cast<unsigned>(version));
      throw RigLogError(m_path,
                        std::string("the MATLAB header gives version ") + text +
                          " (level 5 files say 0x0100, v7.3 files 0x0200): not a MAT file this "
                          "program reads",
                        at(124));
    }
  }

private:
  static FileLocation at(std::uint64_t offset)
  {
    FileLocation l;
    l.byteOffset = static_cast<std::int64_t>(offset);
    return l;
  }

  [[noreturn]] void truncated(std::uint64_t offset, const std::string& what)
  {
    throw RigLogError(m_path, what, at(offset), RigLogProblem::Truncated);
  }

  [[noreturn]] void inconsistent(std::uint64_t offset, const std::string& what)
  {
    throw RigLogError(m_path, what, at(offset), RigLogProblem::General);
  }

  static std::string quoted(const std::string& name, std::size_t index)
  {
    return name.empty() ? "variable " + std::to_string(index) : "variable \"" + name + "\"";
  }

  // ---- level 5 -------------------------------------------------------------------------------

  void checkLevel5(const ByteOrder& order)
  {
    std::uint64_t pos = 128;
    std::size_t index = 0;
    while (pos < m_fileBytes)
    {
      ++index;
      const std::uint64_t left = m_fileBytes - pos;
      const auto head = readAt(pos, std::min<std::uint64_t>(left, 8));
      const auto tag = readTag(head.data(), head.size(), 0, order);
      if (!tag)
        truncated(pos,
                  "the file ends inside the header of variable " + std::to_string(index) + " (" +
                    std::to_string(left) + " of 8 bytes): it was cut short");
      if (tag->type == kMiCompressed)
        checkCompressed(pos, *tag, index, order);
      else if (tag->type == kMiMatrix)
        checkMatrixElement(pos, *tag, index, order);
      else if (tag->dataAt + tag->bytes > left)
        truncated(pos,
                  "the file ends inside data element " + std::to_string(index) + ": it needs " +
                    std::to_string(tag->bytes) + " bytes, " +
                    std::to_string(left - std::min(left, tag->dataAt)) +
                    " are present (the file was cut short)");
      if (tag->next >= left)
        break; // the last element (its padding may be missing, its data is all there)
      pos += tag->next;
    }
  }

  /// Parses array flags, dimensions and name of a matrix element whose content (after its own
  /// tag) is `content`, `contentBytes` long in all, of which `content.size()` are given.
  MatrixHead matrixHead(const std::vector<unsigned char>& content,
                        std::uint64_t elementAt,
                        std::size_t index,
                        const ByteOrder& order,
                        std::uint64_t& dataTagAt)
  {
    MatrixHead h;
    const unsigned char* b = content.data();
    const std::uint64_t n = content.size();
    auto bad = [&](const std::string& what) -> void
    { inconsistent(elementAt, quoted(h.name, index) + ": " + what); };
    const auto flags = readTag(b, n, 0, order);
    if (!flags || flags->type != kMiUInt32 || flags->bytes < 8 || flags->dataAt + 8 > n)
      bad("its array flags are missing or damaged");
    const std::uint32_t word = order.u32(b + flags->dataAt);
    h.arrayClass = word & 0xffu;
    h.complex = (word & 0x0800u) != 0;
    const auto dims = readTag(b, n, flags->next, order);
    if (!dims || dims->type != kMiInt32 || dims->bytes < 8 || dims->bytes % 4 != 0 ||
        dims->dataAt + dims->bytes > n)
      bad("its dimensions are missing or damaged");
    for (std::uint64_t i = 0; i < dims->bytes / 4; ++i)
    {
      const auto d = static_cast<std::int32_t>(order.u32(b + dims->dataAt + 4 * i));
      if (d < 0)
        bad("it has a negative dimension");
      h.values *= static_cast<std::uint64_t>(d);
      h.dimsText += (i ? " x " : "") + std::to_string(d);
      if (h.values > (1ull << 48))
        bad("its dimensions (" + h.dimsText + "...) are impossibly large");
    }
    const auto name = readTag(b, n, dims->next, order);
    if (!name || name->dataAt + name->bytes > n)
      bad("its name is missing or damaged");
    h.name.assign(reinterpret_cast<const char*>(b + name->dataAt),
                  static_cast<std::size_t>(name->bytes));
    dataTagAt = name->next;
    return h;
  }

  /// Checks that the real (and imaginary) part after the head holds h.values values and ends
  /// inside the element; `present` says how many of the element's content bytes the file holds
  /// (less than contentBytes when it was cut short).
  void checkMatrixData(const MatrixHead& h,
                       const std::vector<unsigned char>& content,
                       std::uint64_t contentBytes,
                       std::uint64_t present,
                       std::uint64_t dataTagAt,
                       std::uint64_t elementAt,
                       std::size_t index,
                       const ByteOrder& order)
  {
    if (!hasPlainData(h.arrayClass) || h.values == 0)
      return; // struct, cell, sparse, object: their layout is matio's business
    const std::string who = quoted(h.name, index) + " (" + h.dimsText + ")";
    std::uint64_t at = dataTagAt;
    for (int part = 0; part < (h.complex ? 2 : 1); ++part)
    {
      const char* partName = part == 0 ? "values" : "imaginary parts";
      if (at + 8 > present && at + 8 <= contentBytes)
        truncated(elementAt,
                  who + " is cut short: the file ends before its " + partName +
                    " start (the file was cut short)");
      const auto tag =
        readTag(content.data(), std::min<std::uint64_t>(content.size(), at + 8), at, order);
      if (!tag)
        inconsistent(elementAt,
                     who + ": its header promises " + partName +
                       " that the variable's element does not hold");
      const std::size_t size = bytesPerValue(tag->type);
      if (size == 0)
        inconsistent(elementAt,
                     who + ": its " + partName + " are stored as an unknown type (" +
                       std::to_string(tag->type) + ")");
      const std::uint64_t need = h.values * size;
      if (tag->bytes != need)
        inconsistent(elementAt,
                     who + ": its dimensions call for " + std::to_string(h.values) + " " +
                       partName + ", its data holds " + std::to_string(tag->bytes / size));
      if (tag->dataAt + tag->bytes > contentBytes)
        inconsistent(elementAt,
                     who + ": its " + partName + " run past the end of the variable's element");
      if (tag->dataAt + tag->bytes > present)
      {
        const std::uint64_t have =
          present > tag->dataAt ? (present - tag->dataAt) / size : std::uint64_t{ 0 };
        truncated(elementAt,
                  who + " is cut short: the file holds " + std::to_string(have) + " of its " +
                    std::to_string(h.values) + " " + partName + " (" + std::to_string(tag->bytes) +
                    " bytes needed from byte " + std::to_string(elementAt + 8 + tag->dataAt) +
                    ", the file ends at byte " + std::to_string(m_fileBytes) + ")");
      }
      at = tag->next;
    }
  }

  void checkMatrixElement(std::uint64_t pos,
                          const Tag& tag,
                          std::size_t index,
                          const ByteOrder& order)
  {
    const std::uint64_t contentAt = pos + tag.dataAt;
    const std::uint64_t present =
      std::min(tag.bytes, m_fileBytes - std::min(m_fileBytes, contentAt));
    // The head (flags, dimensions, name, data tags) lies in the first bytes; a head longer
    // than this is a name or rank no MATLAB writes.
    const std::uint64_t headBytes = std::min<std::uint64_t>(present, 1 << 16);
    const auto content = readAt(contentAt, headBytes);
    std::uint64_t dataTagAt = 0;
    MatrixHead h;
    try
    {
      h = matrixHead(content, pos, index, order, dataTagAt);
    }
    catch (const RigLogError&)
    {
      if (present == tag.bytes || headBytes < present)
        throw;
      truncated(pos,
                "variable " + std::to_string(index) +
                  " is cut short: the file ends inside its header (the file was cut short)");
    }
    checkMatrixData(h, content, tag.bytes, present, dataTagAt, pos, index, order);
    if (present < tag.bytes)
      truncated(pos,
                quoted(h.name, index) + " is cut short: it needs " + std::to_string(tag.bytes) +
                  " bytes, the file holds " + std::to_string(present) +
                  " of them (the file was cut short)");
  }

  void checkCompressed(std::uint64_t pos, const Tag& tag, std::size_t index, const ByteOrder& order)
  {
    const std::uint64_t contentAt = pos + tag.dataAt;
    const std::uint64_t present =
      std::min(tag.bytes, m_fileBytes - std::min(m_fileBytes, contentAt));
    // Inflate in blocks; keep the first 64 KiB of output (tag and head of the matrix).
    z_stream z{};
    if (inflateInit(&z) != Z_OK)
      throw RigLogError(m_path, "cannot start decompression", at(pos));
    struct End
    {
      z_stream* z;
      ~End() { inflateEnd(z); }
    } end{ &z };
    std::vector<unsigned char> headOut;
    std::vector<unsigned char> in(1 << 18), out(1 << 18);
    std::uint64_t fed = 0, inflated = 0;
    int rc = Z_OK;
    m_in.clear();
    m_in.seekg(static_cast<std::streamoff>(contentAt));
    while (rc != Z_STREAM_END)
    {
      if (z.avail_in == 0)
      {
        if (fed >= present)
          break;
        const auto n = std::min<std::uint64_t>(in.size(), present - fed);
        m_in.read(reinterpret_cast<char*>(in.data()), static_cast<std::streamsize>(n));
        if (static_cast<std::uint64_t>(m_in.gcount()) != n)
          throw RigLogError(m_path, "read error", at(contentAt + fed));
        fed += n;
        z.next_in = in.data();
        z.avail_in = static_cast<uInt>(n);
      }
      z.next_out = out.data();
      z.avail_out = static_cast<uInt>(out.size());
      rc = inflate(&z, Z_NO_FLUSH);
      if (rc != Z_OK && rc != Z_STREAM_END)
      {
        if (present < tag.bytes)
          break; // reported as cut short below
        inconsistent(pos,
                     "compressed variable " + std::to_string(index) +
                       " is damaged (its compressed data does not decompress" +
                       (z.msg ? std::string(": ") + z.msg : std::string()) + ")");
      }
      const std::size_t produced = out.size() - z.avail_out;
      if (headOut.size() < (1u << 16))
        headOut.insert(headOut.end(),
                       out.begin(),
                       out.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(
                                       produced, (1u << 16) - headOut.size())));
      inflated += produced;
    }
    // What the inflated stream says about itself.
    std::string who = "compressed variable " + std::to_string(index);
    const auto inner = readTag(headOut.data(), headOut.size(), 0, order);
    if (inner && inner->type == kMiMatrix && headOut.size() > inner->dataAt)
    {
      const std::vector<unsigned char> content(
        headOut.begin() + static_cast<std::ptrdiff_t>(inner->dataAt), headOut.end());
      std::uint64_t dataTagAt = 0;
      try
      {
        const MatrixHead h = matrixHead(content, pos, index, order, dataTagAt);
        who = quoted(h.name, index);
        if (rc == Z_STREAM_END)
        {
          const std::uint64_t contentPresent = inflated - std::min(inflated, inner->dataAt);
          checkMatrixData(h, content, inner->bytes, contentPresent, dataTagAt, pos, index, order);
          if (contentPresent < inner->bytes)
            inconsistent(pos,
                         who + ": its header promises " + std::to_string(inner->bytes) +
                           " bytes, its compressed data holds " + std::to_string(contentPresent));
        }
      }
      catch (const RigLogError&)
      {
        if (rc == Z_STREAM_END)
          throw;
        // A cut stream may end inside the head: the cut is the error to report.
      }
    }
    if (rc != Z_STREAM_END || present < tag.bytes)
      truncated(pos,
                who + " is cut short: its compressed data needs " + std::to_string(tag.bytes) +
                  " bytes, the file holds " + std::to_string(present) +
                  " of them (the file was cut short)");
  }

  // ---- level 4 -------------------------------------------------------------------------------

  void checkLevel4()
  {
    std::uint64_t pos = 0;
    std::size_t index = 0;
    while (pos < m_fileBytes)
    {
      ++index;
      const std::uint64_t left = m_fileBytes - pos;
      if (left < 20)
        truncated(pos,
                  "the file ends inside the header of matrix " + std::to_string(index) +
                    " (the file was cut short)");
      const auto head = readAt(pos, 20);
      // Byte order from the type word: little-endian types are 0..4052, big-endian 1000..
      std::optional<ByteOrder> order;
      for (bool swap : { false, true })
      {
        const ByteOrder o(swap);
        const std::uint32_t type = o.u32(head.data());
        if (type < 5000 && (type / 100) % 10 == 0 && (type / 10) % 10 <= 5 && type % 10 <= 2)
        {
          order = o;
          break;
        }
      }
      if (!order && index == 1)
        return; // not a level-4 file: matio will say what it is not
      if (!order)
        inconsistent(pos,
                     "matrix " + std::to_string(index) +
                       " does not start with a level-4 matrix header (a damaged file)");
      // matio allocates the name before reading it (fuzz_mat: a second header naming
      // 0x608b0000 bytes cost 1.6 GB and 20 s); MATLAB names are at most 63 characters.
      if (order->u32(head.data() + 16) > 4096)
        inconsistent(pos,
                     "matrix " + std::to_string(index) + " claims a name of " +
                       std::to_string(order->u32(head.data() + 16)) + " bytes (a damaged file)");
      const std::uint32_t type = order->u32(head.data());
      const std::uint64_t rows = order->u32(head.data() + 4);
      const std::uint64_t cols = order->u32(head.data() + 8);
      const bool imag = order->u32(head.data() + 12) != 0;
      const std::uint64_t nameBytes = order->u32(head.data() + 16);
      static constexpr std::array<std::uint64_t, 6> kSizes = { 8, 4, 4, 2, 2, 1 };
      const std::uint64_t bytes = rows * cols * kSizes[(type / 10) % 10] * (imag ? 2 : 1);
      const std::uint64_t need = 20 + nameBytes + bytes;
      if (need > left)
        truncated(pos,
                  "matrix " + std::to_string(index) + " (" + std::to_string(rows) + " x " +
                    std::to_string(cols) + ") is cut short: it needs " + std::to_string(need) +
                    " bytes, the file holds " + std::to_string(left) + " (the file was cut short)");
      pos += need;
    }
  }

  // ---- v7.3 (HDF5) ---------------------------------------------------------------------------

  void checkHdf5()
  {
    static const unsigned char kSignature[8] = { 0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n' };
    // The superblock sits at 0, 512, 1024, 2048, ...; MATLAB puts it behind its 512-byte header.
    for (std::uint64_t at = 512; at + 8 <= m_fileBytes; at *= 2)
    {
      const auto sig = readAt(at, 8);
      if (std::memcmp(sig.data(), kSignature, 8) != 0)
        continue;
      if (at + 64 > m_fileBytes)
        truncated(at, "the file ends inside its HDF5 superblock (the file was cut short)");
      const auto sb = readAt(at, std::min<std::uint64_t>(m_fileBytes - at, 96));
      const ByteOrder le(false); // HDF5 is little-endian
      const unsigned version = sb[8];
      std::uint64_t offsetSize = 0, baseAt = 0, eofAt = 0;
      if (version <= 1)
      {
        offsetSize = sb[13];
        const std::uint64_t fields = 24 + (version == 1 ? 4 : 0);
        baseAt = fields;
        eofAt = fields + 2 * offsetSize;
      }
      else if (version <= 3)
      {
        offsetSize = sb[9];
        baseAt = 12;
        eofAt = 12 + 2 * offsetSize;
      }
      else
        return; // a newer superblock: HDF5 checks it
      if (offsetSize != 8 && offsetSize != 4)
        return;
      if (eofAt + offsetSize > sb.size())
        truncated(at, "the file ends inside its HDF5 superblock (the file was cut short)");
      auto read = [&](std::uint64_t o)
      { return offsetSize == 8 ? le.u64(sb.data() + o) : le.u32(sb.data() + o); };
      const std::uint64_t base = read(baseAt);
      const std::uint64_t eof = read(eofAt);
      // HDF5 compares the stored end of file with the file's size (H5F__super_read): the
      // stored address counts from the start of the file, user block included.
      (void)base;
      if (eof > m_fileBytes && eof < (1ull << 60))
        truncated(at,
                  "the file is cut short: its HDF5 header says the file is " + std::to_string(eof) +
                    " bytes long, it holds " + std::to_string(m_fileBytes));
      return;
    }
  }

  const std::string& m_path;
  std::uint64_t m_fileBytes;
  std::ifstream m_in;
};

} // namespace

void checkMatFileLayout(const std::string& path)
{
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec)
    throw RigLogError(path, "cannot open file: " + ec.message());
  if (bytes == 0)
    throw RigLogError(path, "empty file", RigLogProblem::Truncated);
  MatLayoutChecker(path, bytes).run();
}

bool isMatHdf5File(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char header[128];
  if (!in.read(reinterpret_cast<char*>(header), sizeof header))
    return false;
  const bool im = header[126] == 'I' && header[127] == 'M';
  const bool mi = header[126] == 'M' && header[127] == 'I';
  if (!im && !mi)
    return false;
  return ByteOrder(mi).u16(header + 124) == 0x0200;
}

} // namespace rotortwin::io
