#include "workbench/SoundCardSource.h"

#include <QAudioFormat>
#include <QAudioSource>
#include <QIODevice>
#include <QMediaDevices>

#include <algorithm>
#include <stdexcept>

namespace rotortwin::workbench
{

namespace
{
/// Receives the captured bytes (push mode) and hands whole frames to the source.
class CaptureSink : public QIODevice
{
public:
  CaptureSink(SoundCardSource* source, int channels)
    : m_source(source)
    , m_frameBytes(static_cast<std::size_t>(channels) * sizeof(float))
  {
    open(QIODevice::WriteOnly);
  }

protected:
  qint64 readData(char*, qint64) override { return -1; }
  qint64 writeData(const char* data, qint64 size) override
  {
    m_carry.append(data, size);
    const std::size_t frames = static_cast<std::size_t>(m_carry.size()) / m_frameBytes;
    if (frames > 0)
    {
      m_source->append(reinterpret_cast<const float*>(m_carry.constData()), frames);
      m_carry.remove(0, static_cast<qsizetype>(frames * m_frameBytes));
    }
    return size;
  }

private:
  SoundCardSource* m_source;
  std::size_t m_frameBytes;
  QByteArray m_carry;
};
} // namespace

QList<QAudioDevice> SoundCardSource::inputDevices()
{
  return QMediaDevices::audioInputs();
}

SoundCardSource::SoundCardSource(const QAudioDevice& device, double metresPerFullScale)
  : m_name(device.description())
  , m_metresPerFullScale(metresPerFullScale)
{
  QAudioFormat format = device.preferredFormat();
  format.setSampleFormat(QAudioFormat::Float);
  format.setChannelCount(std::min(8, device.maximumChannelCount()));
  if (format.channelCount() < 2)
    throw std::runtime_error("the sound input '" + m_name.toStdString() +
                             "' has one channel; the keyphasor and at least one probe need two");
  if (!device.isFormatSupported(format))
    throw std::runtime_error("the sound input '" + m_name.toStdString() +
                             "' does not deliver float samples at " +
                             std::to_string(format.sampleRate()) + " Hz");
  m_rateHz = format.sampleRate();
  m_channels = format.channelCount();
  m_pending.assign(static_cast<std::size_t>(m_channels), {});
  m_audio = std::make_unique<QAudioSource>(device, format);
  m_sink = std::make_unique<CaptureSink>(this, m_channels);
  m_audio->start(m_sink.get());
  if (m_audio->error() != QAudio::NoError)
    throw std::runtime_error("the sound input '" + m_name.toStdString() + "' could not be opened");
}

SoundCardSource::~SoundCardSource()
{
  if (m_audio)
    m_audio->stop();
}

void SoundCardSource::append(const float* interleaved, std::size_t frames)
{
  std::lock_guard lock(m_mutex);
  const auto blockFrames = static_cast<std::size_t>(0.1 * m_rateHz);
  for (std::size_t k = 0; k < frames; ++k)
  {
    for (int c = 0; c < m_channels; ++c)
      m_pending[static_cast<std::size_t>(c)].push_back(
        interleaved[k * static_cast<std::size_t>(m_channels) + static_cast<std::size_t>(c)]);
    if (m_pending.front().size() == blockFrames)
    {
      io::SampleBlock b;
      b.sequence = m_sequence++;
      b.sampleRateHz = m_rateHz;
      b.firstSampleTimeS = static_cast<double>(m_framesDone) / m_rateHz;
      for (int c = 0; c < m_channels; ++c)
      {
        b.channels.push_back(c == 0 ? io::StreamChannel{ "KP", "FS" }
                                    : io::StreamChannel{ "ch" + std::to_string(c + 1), "m" });
        auto& v = m_pending[static_cast<std::size_t>(c)];
        if (c > 0)
          for (double& x : v)
            x *= m_metresPerFullScale;
        b.samples.push_back(std::move(v));
        v.clear();
      }
      m_framesDone += blockFrames;
      m_blocks.push_back(std::move(b));
    }
  }
  m_arrived.notify_one();
}

io::SourceStatus SoundCardSource::next(io::SampleBlock& block, std::chrono::milliseconds timeout)
{
  std::unique_lock lock(m_mutex);
  m_arrived.wait_for(lock, timeout, [this] { return m_stopped || !m_blocks.empty(); });
  if (!m_blocks.empty())
  {
    block = std::move(m_blocks.front());
    m_blocks.pop_front();
    return io::SourceStatus::Block;
  }
  return m_stopped ? io::SourceStatus::Ended : io::SourceStatus::Waiting;
}

void SoundCardSource::stop()
{
  {
    std::lock_guard lock(m_mutex);
    m_stopped = true;
  }
  m_arrived.notify_all();
}

std::string SoundCardSource::description() const
{
  return "sound input " + m_name.toStdString();
}

std::vector<std::string> SoundCardSource::takeNotices()
{
  return {};
}

} // namespace rotortwin::workbench
