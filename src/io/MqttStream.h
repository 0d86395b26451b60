#pragma once
/// Sample blocks over MQTT (through libmosquitto): a source that subscribes to a topic and
/// decodes each message as a block (BlockPayload.h, binary or JSON), and a publisher that sends
/// blocks (for tests, demonstrations and bridging a replay onto a network).
///
/// The source keeps the connection alive by itself: a lost broker is reported as a notice and
/// reconnected (every 1 to 10 s) while the stream monitor reports the stall; a message that
/// does not decode is reported with its topic and what is wrong, and skipped. Messages are
/// queued between libmosquitto's network thread and the consumer; when the consumer falls more
/// than maxQueuedBlocks behind, the oldest are discarded and the loss said (the monitor also
/// sees it as a gap in the sequence numbers).

#include "io/SampleStream.h"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

struct mosquitto;
struct mosquitto_message;

namespace rotortwin::io
{

/// mqtt://HOST[:PORT]/TOPIC[?qos=0|1|2]; PORT defaults to 1883, the topic may hold '/' and the
/// wildcards + and #.
struct MqttAddress
{
  std::string host;
  int port = 1883;
  std::string topic;
  int qos = 1;

  std::string text() const;
};
/// Throws std::invalid_argument naming what is wrong with the text.
MqttAddress parseMqttAddress(const std::string& text);

struct MqttSourceSettings
{
  std::size_t maxQueuedBlocks = 4096;
  /// MQTT keep-alive interval [s]: the broker and the client notice a dead link within 1.5 x.
  int keepAliveS = 10;
};

class MqttSource : public SampleSource
{
public:
  /// Starts connecting at once (asynchronously); throws std::runtime_error when libmosquitto
  /// refuses the address outright (no such host name).
  explicit MqttSource(MqttAddress address, MqttSourceSettings settings = {});
  ~MqttSource() override;

  SourceStatus next(SampleBlock& block, std::chrono::milliseconds timeout) override;
  void stop() override;
  std::string description() const override;
  std::vector<std::string> takeNotices() override;

  /// True once subscribed (for tests that must not publish before).
  bool subscribed() const { return m_subscribed; }
  std::uint64_t messagesReceived() const { return m_received; }

private:
  static void onConnect(mosquitto*, void* self, int rc);
  static void onDisconnect(mosquitto*, void* self, int rc);
  static void onSubscribe(mosquitto*, void* self, int, int, const int*);
  static void onMessage(mosquitto*, void* self, const mosquitto_message* message);
  void notice(std::string text);

  MqttAddress m_address;
  MqttSourceSettings m_settings;
  mosquitto* m_client = nullptr;
  std::mutex m_mutex;
  std::condition_variable m_arrived;
  std::deque<SampleBlock> m_queue;
  std::vector<std::string> m_notices;
  std::atomic<bool> m_stop{ false };
  std::atomic<bool> m_subscribed{ false };
  std::atomic<std::uint64_t> m_received{ 0 };
  bool m_wasConnected = false;
  std::uint64_t m_overflow = 0;
};

class MqttPublisher
{
public:
  /// Connects (blocking, up to about keepAlive) and starts the network thread; throws
  /// std::runtime_error naming the address when the broker cannot be reached.
  explicit MqttPublisher(MqttAddress address);
  ~MqttPublisher();
  MqttPublisher(const MqttPublisher&) = delete;
  MqttPublisher& operator=(const MqttPublisher&) = delete;

  void publish(const SampleBlock& block, bool json = false);
  /// Wait until the broker has acknowledged every message published (QoS 1/2) or they have
  /// been written to the socket (QoS 0); false when timeoutMs passed first.
  bool waitForDelivery(int timeoutMs);

private:
  static void onPublish(mosquitto*, void* self, int mid);
  MqttAddress m_address;
  mosquitto* m_client = nullptr;
  std::mutex m_mutex;
  std::condition_variable m_delivered;
  std::uint64_t m_published = 0;
  std::uint64_t m_acknowledged = 0;
};

} // namespace rotortwin::io
