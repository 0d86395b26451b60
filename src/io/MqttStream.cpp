#include "io/MqttStream.h"

#include "io/BlockPayload.h"

#include <mosquitto.h>

#include <charconv>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace rotortwin::io
{

namespace
{
void initLibrary()
{
  static std::once_flag once;
  std::call_once(once, [] { mosquitto_lib_init(); });
}

std::string clientId(const char* role)
{
  static std::atomic<unsigned> counter{ 0 };
  return std::string("rotortwin-") + role + "-" +
         std::to_string(static_cast<unsigned long>(
           std::chrono::steady_clock::now().time_since_epoch().count() % 1000000007)) +
         "-" + std::to_string(counter++);
}
} // namespace

std::string MqttAddress::text() const
{
  return "mqtt://" + host + ":" + std::to_string(port) + "/" + topic;
}

MqttAddress parseMqttAddress(const std::string& text)
{
  const std::string scheme = "mqtt://";
  if (text.rfind(scheme, 0) != 0)
    throw std::invalid_argument("'" + text + "' is not an MQTT address (mqtt://HOST:PORT/TOPIC)");
  std::string rest = text.substr(scheme.size());
  MqttAddress a;
  if (const auto q = rest.find('?'); q != std::string::npos)
  {
    const std::string query = rest.substr(q + 1);
    rest = rest.substr(0, q);
    if (query == "qos=0" || query == "qos=1" || query == "qos=2")
      a.qos = query.back() - '0';
    else
      throw std::invalid_argument("MQTT address: unknown setting '" + query +
                                  "' (qos=0, qos=1 or qos=2)");
  }
  const auto slash = rest.find('/');
  if (slash == std::string::npos || slash + 1 >= rest.size())
    throw std::invalid_argument("MQTT address '" + text +
                                "' names no topic (mqtt://HOST:PORT/TOPIC)");
  a.topic = rest.substr(slash + 1);
  std::string hostPort = rest.substr(0, slash);
  if (const auto colon = hostPort.rfind(':'); colon != std::string::npos)
  {
    const std::string port = hostPort.substr(colon + 1);
    int p = 0;
    const auto r = std::from_chars(port.data(), port.data() + port.size(), p);
    if (r.ec != std::errc() || r.ptr != port.data() + port.size() || p < 1 || p > 65535)
      throw std::invalid_argument("MQTT address: '" + port + "' is not a port (1 to 65535)");
    a.port = p;
    hostPort = hostPort.substr(0, colon);
  }
  if (hostPort.empty())
    throw std::invalid_argument("MQTT address '" + text + "' names no host");
  a.host = hostPort;
  return a;
}

MqttSource::MqttSource(MqttAddress address, MqttSourceSettings settings)
  : m_address(std::move(address))
  , m_settings(settings)
{
  initLibrary();
  m_client = mosquitto_new(clientId("live").c_str(), true, this);
  if (!m_client)
    throw std::runtime_error("MQTT: cannot create a client (out of memory)");
  mosquitto_connect_callback_set(m_client, &MqttSource::onConnect);
  mosquitto_disconnect_callback_set(m_client, &MqttSource::onDisconnect);
  mosquitto_subscribe_callback_set(m_client, &MqttSource::onSubscribe);
  mosquitto_message_callback_set(m_client, &MqttSource::onMessage);
  mosquitto_reconnect_delay_set(m_client, 1, 10, true);
  const int rc = mosquitto_connect_async(
    m_client, m_address.host.c_str(), m_address.port, m_settings.keepAliveS);
  if (rc != MOSQ_ERR_SUCCESS && rc != MOSQ_ERR_ERRNO)
  {
    mosquitto_destroy(m_client);
    throw std::runtime_error(m_address.text() + ": cannot connect (" + mosquitto_strerror(rc) +
                             ")");
  }
  if (rc == MOSQ_ERR_ERRNO)
    notice(m_address.text() + ": the broker is not reachable yet; trying again");
  mosquitto_loop_start(m_client);
}

MqttSource::~MqttSource()
{
  stop();
  mosquitto_loop_stop(m_client, true);
  mosquitto_destroy(m_client);
}

void MqttSource::notice(std::string text)
{
  std::lock_guard lock(m_mutex);
  m_notices.push_back(std::move(text));
}

void MqttSource::onConnect(mosquitto* client, void* self, int rc)
{
  auto* s = static_cast<MqttSource*>(self);
  if (rc != 0)
  {
    s->notice(s->m_address.text() + ": the broker refused the connection (" +
              mosquitto_connack_string(rc) + ")");
    return;
  }
  if (s->m_wasConnected)
    s->notice(s->m_address.text() + ": connected again");
  s->m_wasConnected = true;
  mosquitto_subscribe(client, nullptr, s->m_address.topic.c_str(), s->m_address.qos);
}

void MqttSource::onDisconnect(mosquitto*, void* self, int rc)
{
  auto* s = static_cast<MqttSource*>(self);
  s->m_subscribed = false;
  if (rc != 0 && !s->m_stop)
    s->notice(s->m_address.text() + ": connection to the broker lost; reconnecting");
}

void MqttSource::onSubscribe(mosquitto*, void* self, int, int, const int*)
{
  static_cast<MqttSource*>(self)->m_subscribed = true;
}

void MqttSource::onMessage(mosquitto*, void* self, const mosquitto_message* message)
{
  auto* s = static_cast<MqttSource*>(self);
  ++s->m_received;
  SampleBlock block;
  try
  {
    block =
      decodeBlock(std::span<const std::uint8_t>(static_cast<const std::uint8_t*>(message->payload),
                                                static_cast<std::size_t>(message->payloadlen)));
  }
  catch (const std::exception& e)
  {
    s->notice("message on topic " + std::string(message->topic) + " skipped: " + e.what());
    return;
  }
  {
    std::lock_guard lock(s->m_mutex);
    if (s->m_queue.size() >= s->m_settings.maxQueuedBlocks)
    {
      s->m_queue.pop_front();
      if (s->m_overflow++ == 0)
        s->m_notices.push_back("blocks arrive faster than they are processed: the oldest "
                               "waiting blocks are discarded");
    }
    s->m_queue.push_back(std::move(block));
  }
  s->m_arrived.notify_one();
}

SourceStatus MqttSource::next(SampleBlock& block, std::chrono::milliseconds timeout)
{
  std::unique_lock lock(m_mutex);
  m_arrived.wait_for(lock, timeout, [this] { return m_stop || !m_queue.empty(); });
  if (!m_queue.empty())
  {
    block = std::move(m_queue.front());
    m_queue.pop_front();
    return SourceStatus::Block;
  }
  return m_stop ? SourceStatus::Ended : SourceStatus::Waiting;
}

void MqttSource::stop()
{
  if (m_stop.exchange(true))
    return;
  mosquitto_disconnect(m_client);
  m_arrived.notify_all();
}

std::string MqttSource::description() const
{
  return m_address.text();
}

std::vector<std::string> MqttSource::takeNotices()
{
  std::lock_guard lock(m_mutex);
  std::vector<std::string> out;
  out.swap(m_notices);
  return out;
}

MqttPublisher::MqttPublisher(MqttAddress address)
  : m_address(std::move(address))
{
  initLibrary();
  m_client = mosquitto_new(clientId("publish").c_str(), true, this);
  if (!m_client)
    throw std::runtime_error("MQTT: cannot create a client (out of memory)");
  mosquitto_publish_callback_set(m_client, &MqttPublisher::onPublish);
  const int rc = mosquitto_connect(m_client, m_address.host.c_str(), m_address.port, 30);
  if (rc != MOSQ_ERR_SUCCESS)
  {
    mosquitto_destroy(m_client);
    throw std::runtime_error(
      m_address.text() + ": cannot connect to the broker (" +
      (rc == MOSQ_ERR_ERRNO ? std::string("not reachable") : std::string(mosquitto_strerror(rc))) +
      ")");
  }
  mosquitto_loop_start(m_client);
}

MqttPublisher::~MqttPublisher()
{
  mosquitto_disconnect(m_client);
  mosquitto_loop_stop(m_client, false);
  mosquitto_destroy(m_client);
}

void MqttPublisher::onPublish(mosquitto*, void* self, int)
{
  auto* p = static_cast<MqttPublisher*>(self);
  {
    std::lock_guard lock(p->m_mutex);
    ++p->m_acknowledged;
  }
  p->m_delivered.notify_all();
}

void MqttPublisher::publish(const SampleBlock& block, bool json)
{
  int rc = 0;
  {
    std::lock_guard lock(m_mutex);
    ++m_published;
  }
  if (json)
  {
    const std::string text = encodeBlockJson(block);
    rc = mosquitto_publish(m_client,
                           nullptr,
                           m_address.topic.c_str(),
                           static_cast<int>(text.size()),
                           text.data(),
                           m_address.qos,
                           false);
  }
  else
  {
    const auto bytes = encodeBlockBinary(block);
    rc = mosquitto_publish(m_client,
                           nullptr,
                           m_address.topic.c_str(),
                           static_cast<int>(bytes.size()),
                           bytes.data(),
                           m_address.qos,
                           false);
  }
  if (rc != MOSQ_ERR_SUCCESS)
  {
    std::lock_guard lock(m_mutex);
    --m_published;
    throw std::runtime_error(m_address.text() + ": publishing failed (" + mosquitto_strerror(rc) +
                             ")");
  }
}

bool MqttPublisher::waitForDelivery(int timeoutMs)
{
  std::unique_lock lock(m_mutex);
  return m_delivered.wait_for(
    lock, std::chrono::milliseconds(timeoutMs), [this] { return m_acknowledged >= m_published; });
}

} // namespace rotortwin::io
