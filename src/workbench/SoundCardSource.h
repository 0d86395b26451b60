#pragma once
/// A sound card input as a live source (Qt Multimedia), since students use USB audio
/// interfaces for acquisition: the input's first channel is the keyphasor ("KP", in units of
/// full scale, "FS"), every further channel a displacement probe ("ch2", "ch3", ... in metres,
/// the full-scale reading times metresPerFullScale, the probe chain's sensitivity). Blocks of
/// 0.1 s, times counted from the first sample captured. The QAudioSource lives on the thread
/// that made this object (the GUI thread, whose event loop feeds it); next() is called by the
/// session's worker.

#include "io/SampleStream.h"

#include <QAudioDevice>
#include <QByteArray>
#include <QString>
#include <QStringList>

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>

class QAudioSource;
class QIODevice;

namespace rotortwin::workbench
{

class SoundCardSource : public io::SampleSource
{
public:
  /// The audio inputs the system has (empty when there are none).
  static QList<QAudioDevice> inputDevices();

  /// Opens the device at its preferred rate with up to 8 channels of float samples; throws
  /// std::runtime_error saying so when it cannot be opened or has fewer than two channels.
  SoundCardSource(const QAudioDevice& device, double metresPerFullScale);
  ~SoundCardSource() override;

  io::SourceStatus next(io::SampleBlock& block, std::chrono::milliseconds timeout) override;
  void stop() override;
  std::string description() const override;
  std::vector<std::string> takeNotices() override;

  /// Called by the sink with interleaved float frames.
  void append(const float* interleaved, std::size_t frames);

private:
  QString m_name;
  double m_rateHz = 0.0;
  int m_channels = 0;
  double m_metresPerFullScale = 1.0;
  std::unique_ptr<QAudioSource> m_audio;
  std::unique_ptr<QIODevice> m_sink;
  std::mutex m_mutex;
  std::condition_variable m_arrived;
  std::vector<std::vector<double>> m_pending;
  std::deque<io::SampleBlock> m_blocks;
  std::uint64_t m_sequence = 0;
  std::uint64_t m_framesDone = 0;
  bool m_stopped = false;
};

} // namespace rotortwin::workbench
