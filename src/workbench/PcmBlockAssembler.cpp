#include "workbench/PcmBlockAssembler.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace rotortwin::workbench
{

const char* PcmBlockAssembler::formatName(QAudioFormat::SampleFormat format)
{
  switch (format)
  {
    case QAudioFormat::UInt8:
      return "8-bit unsigned integer";
    case QAudioFormat::Int16:
      return "16-bit integer";
    case QAudioFormat::Int32:
      return "32-bit integer";
    case QAudioFormat::Float:
      return "32-bit float";
    default:
      return "unknown";
  }
}

double PcmBlockAssembler::fullScaleValue(QAudioFormat::SampleFormat format, const char* sample)
{
  switch (format)
  {
    case QAudioFormat::UInt8:
      return (static_cast<double>(static_cast<unsigned char>(*sample)) - 128.0) / 128.0;
    case QAudioFormat::Int16:
    {
      std::int16_t v;
      std::memcpy(&v, sample, sizeof v);
      return static_cast<double>(v) / 32768.0;
    }
    case QAudioFormat::Int32:
    {
      std::int32_t v;
      std::memcpy(&v, sample, sizeof v);
      return static_cast<double>(v) / 2147483648.0;
    }
    case QAudioFormat::Float:
    {
      float v;
      std::memcpy(&v, sample, sizeof v);
      return static_cast<double>(v);
    }
    default:
      return std::nan("");
  }
}

PcmBlockAssembler::PcmBlockAssembler(const QAudioFormat& format,
                                     double metresPerFullScale,
                                     double blockDurationS)
  : m_format(format.sampleFormat())
  , m_channels(format.channelCount())
  , m_bytesPerSample(format.bytesPerSample())
  , m_rateHz(format.sampleRate())
  , m_metresPerFullScale(metresPerFullScale)
{
  if (m_format != QAudioFormat::UInt8 && m_format != QAudioFormat::Int16 &&
      m_format != QAudioFormat::Int32 && m_format != QAudioFormat::Float)
    throw std::invalid_argument("the sound input delivers samples in a format RotorTwin does not "
                                "read (it reads 8-, 16- and 32-bit integers and 32-bit floats)");
  if (m_channels < 2)
    throw std::invalid_argument("the sound input has " + std::to_string(m_channels) +
                                " channel(s); the keyphasor and at least one probe need two");
  if (!(m_rateHz > 0.0))
    throw std::invalid_argument("the sound input reports no sample rate");
  if (!(metresPerFullScale > 0.0) || !std::isfinite(metresPerFullScale))
    throw std::invalid_argument("the probe sensitivity (mm per full scale) must be positive");
  const double frames = std::round(blockDurationS * m_rateHz);
  if (!(frames >= 1.0))
    throw std::invalid_argument("the block duration is shorter than one sample");
  m_framesPerBlock = static_cast<std::size_t>(frames);
  m_pending.assign(static_cast<std::size_t>(m_channels), {});
  for (auto& p : m_pending)
    p.reserve(m_framesPerBlock);
  for (int c = 0; c < m_channels; ++c)
    m_channelInfo.push_back(c == 0 ? io::StreamChannel{ "KP", "FS" }
                                   : io::StreamChannel{ "ch" + std::to_string(c + 1), "m" });
}

void PcmBlockAssembler::append(const char* bytes, qint64 size)
{
  if (size <= 0)
    return;
  const std::size_t frameBytes = static_cast<std::size_t>(m_channels * m_bytesPerSample);
  // Finish a frame cut at the end of the previous piece.
  qint64 offset = 0;
  if (!m_carry.isEmpty())
  {
    const qint64 need = static_cast<qint64>(frameBytes) - m_carry.size();
    const qint64 take = std::min(need, size);
    m_carry.append(bytes, take);
    offset = take;
    if (m_carry.size() < static_cast<qsizetype>(frameBytes))
      return;
  }
  auto takeFrame = [&](const char* frame)
  {
    for (int c = 0; c < m_channels; ++c)
    {
      const double v = fullScaleValue(m_format, frame + c * m_bytesPerSample);
      m_pending[static_cast<std::size_t>(c)].push_back(c == 0 ? v : v * m_metresPerFullScale);
    }
    ++m_framesReceived;
    if (m_pending.front().size() == m_framesPerBlock)
      completeBlock();
  };
  if (!m_carry.isEmpty())
  {
    takeFrame(m_carry.constData());
    m_carry.clear();
  }
  while (static_cast<std::size_t>(size - offset) >= frameBytes)
  {
    takeFrame(bytes + offset);
    offset += static_cast<qint64>(frameBytes);
  }
  if (offset < size)
    m_carry.append(bytes + offset, size - offset);
}

void PcmBlockAssembler::completeBlock()
{
  io::SampleBlock b;
  b.sequence = m_sequence++;
  b.sampleRateHz = m_rateHz;
  b.firstSampleTimeS = static_cast<double>(m_framesDone) / m_rateHz;
  b.channels = m_channelInfo;
  b.samples.resize(m_pending.size());
  for (std::size_t c = 0; c < m_pending.size(); ++c)
  {
    b.samples[c] = std::move(m_pending[c]);
    m_pending[c] = {};
    m_pending[c].reserve(m_framesPerBlock);
  }
  m_framesDone += m_framesPerBlock;
  m_blocks.push_back(std::move(b));
}

std::vector<io::SampleBlock> PcmBlockAssembler::takeBlocks()
{
  std::vector<io::SampleBlock> out;
  out.swap(m_blocks);
  return out;
}

} // namespace rotortwin::workbench
