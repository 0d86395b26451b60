#pragma once
/// A sound card input as a live source (Qt Multimedia), since students use USB audio
/// interfaces for acquisition. The input's bytes go through a PcmBlockAssembler (the audio
/// format's int16 / int32 / uint8 / float PCM, its channel count and rate, to blocks of 0.1 s):
/// channel 1 is the keyphasor ("KP", in full scale, "FS"), every further channel a displacement
/// probe ("ch2", "ch3", ... in metres: the full-scale reading times metresPerFullScale, the
/// probe chain's sensitivity). Times count from the first frame captured.
///
/// The capture device (QAudioSource's, or any open QIODevice handed in: tests feed synthetic PCM
/// through a QBuffer) is read on the thread that made this object (the GUI thread, whose event
/// loop delivers readyRead); next() is called by the session's worker.

#include "io/SampleStream.h"
#include "workbench/PcmBlockAssembler.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QObject>
#include <QPointer>
#include <QString>

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

class QAudioSource;
class QIODevice;

namespace rotortwin::workbench
{

class SoundCardSource : public io::SampleSource
{
public:
  /// The audio inputs the system has (empty when there are none).
  static QList<QAudioDevice> inputDevices();

  /// Opens the device with up to 8 channels in its preferred sample format (float, int16,
  /// int32 or uint8) and rate; throws std::runtime_error saying so when it cannot be opened,
  /// has fewer than two channels, or offers no format RotorTwin reads.
  SoundCardSource(const QAudioDevice& device, double metresPerFullScale);
  /// Reads an already open device delivering PCM in `format` (tests, files); `name` is shown
  /// in the description. Throws std::invalid_argument as PcmBlockAssembler does.
  SoundCardSource(QIODevice* capture,
                  const QAudioFormat& format,
                  double metresPerFullScale,
                  const QString& name);
  ~SoundCardSource() override;

  io::SourceStatus next(io::SampleBlock& block, std::chrono::milliseconds timeout) override;
  void stop() override;
  std::string description() const override;
  std::vector<std::string> takeNotices() override;

  /// Bytes as the device delivers them (called on readyRead; public for tests).
  void append(const char* bytes, qint64 size);
  const QAudioFormat& format() const { return m_format; }

private:
  void attach(QIODevice* capture);
  void readAvailable();

  QString m_name;
  QAudioFormat m_format;
  std::unique_ptr<PcmBlockAssembler> m_assembler;
  std::unique_ptr<QAudioSource> m_audio;
  QPointer<QIODevice> m_capture;
  /// Context of the readyRead connection (gone with this object).
  QObject m_context;
  std::mutex m_mutex;
  std::condition_variable m_arrived;
  std::deque<io::SampleBlock> m_blocks;
  std::vector<std::string> m_notices;
  bool m_stopped = false;
};

} // namespace rotortwin::workbench
