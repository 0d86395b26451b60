#pragma once
/// From a sound card's byte stream to the project's sample blocks (io::SampleBlock): interleaved
/// PCM frames in the audio format Qt Multimedia reports (QAudioFormat: unsigned 8-bit, signed
/// 16-bit, signed 32-bit or 32-bit float samples, in the machine's byte order; any channel count
/// from 2; any rate) are cut into blocks of a fixed duration, one vector per channel.
///
/// Conventions: a sample is read as a fraction of full scale, FS: int16 v / 32768, int32
/// v / 2147483648, uint8 (v - 128) / 128, float as it is (so the most negative integer code is
/// exactly -1 FS). Channel 1 is the keyphasor, named "KP" in FS; channels 2, 3, ... are
/// displacement probes "ch2", "ch3", ... in metres: FS times metresPerFullScale, the probe
/// chain's sensitivity (the displacement that drives the input to full scale). Times count from
/// the first frame: block k starts at k * framesPerBlock / rate. Bytes may arrive in pieces of
/// any size; a frame cut between two pieces is kept until its rest arrives.

#include "io/SampleStream.h"

#include <QAudioFormat>
#include <QByteArray>

#include <cstdint>
#include <vector>

namespace rotortwin::workbench
{

class PcmBlockAssembler
{
public:
  /// Throws std::invalid_argument naming what is wrong, in the user's words: a sample format
  /// it does not know, fewer than two channels (the keyphasor and at least one probe), no
  /// rate, a sensitivity that is not positive, a block shorter than one frame.
  PcmBlockAssembler(const QAudioFormat& format,
                    double metresPerFullScale,
                    double blockDurationS = 0.1);

  /// Bytes as they came from the device.
  void append(const char* bytes, qint64 size);
  void append(const QByteArray& bytes) { append(bytes.constData(), bytes.size()); }
  /// The blocks completed so far, oldest first (each returned once).
  std::vector<io::SampleBlock> takeBlocks();

  double sampleRateHz() const { return m_rateHz; }
  int channelCount() const { return m_channels; }
  std::size_t framesPerBlock() const { return m_framesPerBlock; }
  /// Frames taken into blocks or waiting for the next one.
  std::uint64_t framesReceived() const { return m_framesReceived; }

  /// The value of one sample in full scale (see the conventions above).
  static double fullScaleValue(QAudioFormat::SampleFormat format, const char* sample);
  /// The format's name as a user reads it ("16-bit integer").
  static const char* formatName(QAudioFormat::SampleFormat format);

private:
  void completeBlock();

  QAudioFormat::SampleFormat m_format;
  int m_channels = 0;
  int m_bytesPerSample = 0;
  double m_rateHz = 0.0;
  double m_metresPerFullScale = 1.0;
  std::size_t m_framesPerBlock = 0;
  QByteArray m_carry;
  std::vector<std::vector<double>> m_pending;
  std::vector<io::StreamChannel> m_channelInfo;
  std::vector<io::SampleBlock> m_blocks;
  std::uint64_t m_sequence = 0;
  std::uint64_t m_framesDone = 0;
  std::uint64_t m_framesReceived = 0;
};

} // namespace rotortwin::workbench
