#include "io/BlockPayload.h"

#include "model/JsonParse.h"

#include <nlohmann/json.hpp>

#include <bit>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace rotortwin::io
{

namespace
{
constexpr char kMagic[4] = { 'R', 'T', 'S', 'B' };
constexpr std::uint16_t kVersion = 1;

template<class T>
void put(std::vector<std::uint8_t>& out, T value)
{
  using U = std::conditional_t<sizeof(T) == 8,
                               std::uint64_t,
                               std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint16_t>>;
  const U bits = std::bit_cast<U>(value);
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
}

void putText(std::vector<std::uint8_t>& out, const std::string& text)
{
  if (text.size() > 65535)
    throw std::runtime_error("channel name or unit longer than 65535 bytes");
  put(out, static_cast<std::uint16_t>(text.size()));
  out.insert(out.end(), text.begin(), text.end());
}

class Reader
{
public:
  explicit Reader(std::span<const std::uint8_t> data)
    : m_data(data)
  {
  }
  template<class T>
  T get(const std::string& what)
  {
    need(sizeof(T), what);
    using U = std::conditional_t<sizeof(T) == 8,
                                 std::uint64_t,
                                 std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint16_t>>;
    U bits = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      bits |= static_cast<U>(static_cast<U>(m_data[m_pos + i]) << (8 * i));
    m_pos += sizeof(T);
    return std::bit_cast<T>(bits);
  }
  std::string text(const std::string& what)
  {
    const auto n = get<std::uint16_t>("the length of " + what);
    need(n, what);
    std::string s(reinterpret_cast<const char*>(m_data.data() + m_pos), n);
    m_pos += n;
    return s;
  }
  void need(std::size_t n, const std::string& what) const
  {
    if (m_data.size() - m_pos < n)
      throw std::runtime_error("the payload ends at byte " + std::to_string(m_data.size()) +
                               ", inside " + what + " (truncated message)");
  }
  std::size_t position() const { return m_pos; }
  std::size_t remaining() const { return m_data.size() - m_pos; }

private:
  std::span<const std::uint8_t> m_data;
  std::size_t m_pos = 0;
};

SampleBlock decodeBinary(std::span<const std::uint8_t> payload)
{
  Reader r(payload);
  r.need(4, "the format mark");
  if (std::memcmp(payload.data(), kMagic, 4) != 0)
    throw std::runtime_error("the payload is neither a RotorTwin binary block (it does not start "
                             "with \"RTSB\") nor JSON");
  (void)r.get<std::uint32_t>("the format mark");
  const auto version = r.get<std::uint16_t>("the format version");
  if (version != kVersion)
    throw std::runtime_error("binary block format version " + std::to_string(version) +
                             " is not known (this program reads version 1)");
  const auto channels = r.get<std::uint16_t>("the channel count");
  if (channels == 0)
    throw std::runtime_error("the block has no channels");
  SampleBlock b;
  b.sequence = r.get<std::uint64_t>("the sequence number");
  b.sampleRateHz = r.get<double>("the sample rate");
  b.firstSampleTimeS = r.get<double>("the first-sample time");
  const auto frames = r.get<std::uint32_t>("the frame count");
  for (std::uint16_t c = 0; c < channels; ++c)
  {
    StreamChannel ch;
    ch.name = r.text("the name of channel " + std::to_string(c + 1));
    ch.unit = r.text("the unit of channel " + std::to_string(c + 1));
    b.channels.push_back(std::move(ch));
  }
  const std::uint64_t bytes = 4ull * channels * frames;
  if (r.remaining() < bytes)
    throw std::runtime_error("the payload ends at byte " + std::to_string(payload.size()) +
                             ", inside the samples (" + std::to_string(bytes) + " bytes promised " +
                             "for " + std::to_string(channels) + " channels x " +
                             std::to_string(frames) + " samples; truncated message)");
  if (r.remaining() > bytes)
    throw std::runtime_error("the payload has " + std::to_string(r.remaining() - bytes) +
                             " bytes after the samples its header promises");
  b.samples.assign(channels, std::vector<double>(frames));
  for (std::uint16_t c = 0; c < channels; ++c)
    for (std::uint32_t k = 0; k < frames; ++k)
      b.samples[c][k] = static_cast<double>(r.get<float>("the samples"));
  return b;
}

const nlohmann::json& field(const nlohmann::json& j, const char* name)
{
  const auto it = j.find(name);
  if (it == j.end())
    throw std::runtime_error(std::string("JSON block: field '") + name + "' is missing");
  return *it;
}

double numberField(const nlohmann::json& j, const char* name)
{
  const auto& v = field(j, name);
  if (!v.is_number())
    throw std::runtime_error(std::string("JSON block: field '") + name + "' is not a number");
  return v.get<double>();
}

SampleBlock decodeJson(std::span<const std::uint8_t> payload)
{
  const nlohmann::json j = model::parseJsonOrFail<nlohmann::json>(
    std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size()),
    [](const model::JsonParseFailure& f)
    {
      // Not a syntax error: the library's out_of_range, a number too large for a double.
      throw std::runtime_error(f.syntax
                                 ? "JSON block: not valid JSON at byte " + std::to_string(f.byte)
                                 : "JSON block: a number is too large for a double");
    });
  if (!j.is_object())
    throw std::runtime_error("JSON block: the payload is not a JSON object");
  if (auto f = j.find("format"); f != j.end() && *f != "rotortwin-block")
    throw std::runtime_error("JSON block: field 'format' is not \"rotortwin-block\"");
  if (auto v = j.find("version"); v != j.end() && *v != 1)
    throw std::runtime_error("JSON block: version " + v->dump() + " is not known (1 is)");
  SampleBlock b;
  const double seq = numberField(j, "sequence");
  if (seq < 0 || seq != static_cast<double>(static_cast<std::uint64_t>(seq)))
    throw std::runtime_error("JSON block: field 'sequence' is not a whole number >= 0");
  b.sequence = static_cast<std::uint64_t>(seq);
  b.sampleRateHz = numberField(j, "rate_hz");
  b.firstSampleTimeS = numberField(j, "t0_s");
  const auto& channels = field(j, "channels");
  const auto& samples = field(j, "samples");
  if (!channels.is_array() || !samples.is_array())
    throw std::runtime_error("JSON block: 'channels' and 'samples' must be arrays");
  if (channels.size() != samples.size())
    throw std::runtime_error("JSON block: " + std::to_string(channels.size()) + " channels but " +
                             std::to_string(samples.size()) + " sample arrays");
  for (std::size_t c = 0; c < channels.size(); ++c)
  {
    const auto& ch = channels[c];
    if (!ch.is_object() || !ch.contains("name") || !ch["name"].is_string())
      throw std::runtime_error("JSON block: channel " + std::to_string(c + 1) + " has no name");
    StreamChannel sc;
    sc.name = ch["name"].get<std::string>();
    if (ch.contains("unit"))
    {
      if (!ch["unit"].is_string())
        throw std::runtime_error("JSON block: the unit of channel '" + sc.name + "' is not text");
      sc.unit = ch["unit"].get<std::string>();
    }
    b.channels.push_back(sc);
    const auto& s = samples[c];
    if (!s.is_array())
      throw std::runtime_error("JSON block: samples of channel '" + sc.name + "' are not an array");
    std::vector<double> v;
    v.reserve(s.size());
    for (std::size_t k = 0; k < s.size(); ++k)
    {
      if (!s[k].is_number())
        throw std::runtime_error("JSON block: sample " + std::to_string(k + 1) + " of channel '" +
                                 sc.name + "' is not a number");
      v.push_back(s[k].get<double>());
    }
    b.samples.push_back(std::move(v));
  }
  return b;
}
} // namespace

std::vector<std::uint8_t> encodeBlockBinary(const SampleBlock& block)
{
  if (block.channels.size() > 65535 || block.samples.size() != block.channels.size())
    throw std::runtime_error("a block must carry 1 to 65535 channels, one sample array each");
  std::vector<std::uint8_t> out(kMagic, kMagic + 4);
  put(out, kVersion);
  put(out, static_cast<std::uint16_t>(block.channels.size()));
  put(out, block.sequence);
  put(out, block.sampleRateHz);
  put(out, block.firstSampleTimeS);
  put(out, static_cast<std::uint32_t>(block.frames()));
  for (const auto& c : block.channels)
  {
    putText(out, c.name);
    putText(out, c.unit);
  }
  out.reserve(out.size() + 4 * block.channels.size() * block.frames());
  for (const auto& s : block.samples)
    for (double v : s)
      put(out, static_cast<float>(v));
  return out;
}

std::string encodeBlockJson(const SampleBlock& block)
{
  nlohmann::ordered_json j;
  j["format"] = "rotortwin-block";
  j["version"] = 1;
  j["sequence"] = block.sequence;
  j["rate_hz"] = block.sampleRateHz;
  j["t0_s"] = block.firstSampleTimeS;
  auto channels = nlohmann::ordered_json::array();
  for (const auto& c : block.channels)
    channels.push_back({ { "name", c.name }, { "unit", c.unit } });
  j["channels"] = channels;
  // Samples as float32 text: the shortest digits that read back as the same float32.
  std::string samples = "[";
  char buffer[32];
  for (std::size_t c = 0; c < block.samples.size(); ++c)
  {
    samples += c ? ",[" : "[";
    for (std::size_t k = 0; k < block.samples[c].size(); ++k)
    {
      const auto r =
        std::to_chars(buffer, buffer + sizeof buffer, static_cast<float>(block.samples[c][k]));
      if (k)
        samples += ',';
      samples.append(buffer, r.ptr);
    }
    samples += "]";
  }
  samples += "]";
  std::string text = j.dump();
  text.pop_back(); // '}'
  return text + ",\"samples\":" + samples + "}";
}

SampleBlock decodeBlock(std::span<const std::uint8_t> payload)
{
  for (std::uint8_t c : payload)
  {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n')
      continue;
    return c == '{' ? decodeJson(payload) : decodeBinary(payload);
  }
  throw std::runtime_error("the payload is empty");
}

} // namespace rotortwin::io
