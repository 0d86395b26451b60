#include "workbench/SoundCardSource.h"

#include <QAudioSource>
#include <QIODevice>
#include <QMediaDevices>

#include <algorithm>
#include <stdexcept>

namespace rotortwin::workbench
{

QList<QAudioDevice> SoundCardSource::inputDevices()
{
  return QMediaDevices::audioInputs();
}

namespace
{
/// The device's format with as many channels as it gives (up to 8), in a sample format the
/// assembler reads: the preferred one first, then float, int32, int16.
QAudioFormat captureFormat(const QAudioDevice& device, const std::string& name)
{
  QAudioFormat format = device.preferredFormat();
  format.setChannelCount(std::min(8, device.maximumChannelCount()));
  if (format.channelCount() < 2)
    throw std::runtime_error("the sound input '" + name +
                             "' has one channel; the keyphasor and at least one probe need two");
  std::vector<QAudioFormat::SampleFormat> tried{
    format.sampleFormat(), QAudioFormat::Float, QAudioFormat::Int32, QAudioFormat::Int16
  };
  for (auto f : tried)
  {
    if (f == QAudioFormat::Unknown)
      continue;
    format.setSampleFormat(f);
    if (device.isFormatSupported(format))
      return format;
  }
  throw std::runtime_error("the sound input '" + name + "' offers no 16-bit, 32-bit or float " +
                           "samples with " + std::to_string(format.channelCount()) +
                           " channels at " + std::to_string(format.sampleRate()) + " Hz");
}
} // namespace

SoundCardSource::SoundCardSource(const QAudioDevice& device, double metresPerFullScale)
  : m_name(device.description())
{
  m_format = captureFormat(device, m_name.toStdString());
  try
  {
    m_assembler = std::make_unique<PcmBlockAssembler>(m_format, metresPerFullScale);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::runtime_error("the sound input '" + m_name.toStdString() + "': " + e.what());
  }
  m_audio = std::make_unique<QAudioSource>(device, m_format);
  QIODevice* capture = m_audio->start();
  if (!capture || m_audio->error() != QAudio::NoError)
    throw std::runtime_error("the sound input '" + m_name.toStdString() + "' could not be opened");
  attach(capture);
}

SoundCardSource::SoundCardSource(QIODevice* capture,
                                 const QAudioFormat& format,
                                 double metresPerFullScale,
                                 const QString& name)
  : m_name(name)
  , m_format(format)
  , m_assembler(std::make_unique<PcmBlockAssembler>(format, metresPerFullScale))
{
  attach(capture);
}

SoundCardSource::~SoundCardSource()
{
  if (m_audio)
    m_audio->stop();
}

void SoundCardSource::attach(QIODevice* capture)
{
  m_capture = capture;
  m_notices.push_back("sound input " + m_name.toStdString() + ": " +
                      std::to_string(m_format.sampleRate()) + " Hz, " +
                      std::to_string(m_format.channelCount()) + " channels of " +
                      PcmBlockAssembler::formatName(m_format.sampleFormat()) +
                      " samples; channel 1 is the keyphasor");
  QObject::connect(capture, &QIODevice::readyRead, &m_context, [this] { readAvailable(); });
  readAvailable();
}

void SoundCardSource::readAvailable()
{
  if (!m_capture)
    return;
  const QByteArray bytes = m_capture->readAll();
  append(bytes.constData(), bytes.size());
}

void SoundCardSource::append(const char* bytes, qint64 size)
{
  std::lock_guard lock(m_mutex);
  if (m_stopped)
    return;
  m_assembler->append(bytes, size);
  auto blocks = m_assembler->takeBlocks();
  if (blocks.empty())
    return;
  for (auto& b : blocks)
    m_blocks.push_back(std::move(b));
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
  std::lock_guard lock(m_mutex);
  std::vector<std::string> out;
  out.swap(m_notices);
  return out;
}

} // namespace rotortwin::workbench
