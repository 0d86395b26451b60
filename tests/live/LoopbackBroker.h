#pragma once
/// A real mosquitto broker (the Debian package, installed by scripts/setup.sh) started by a test
/// on the loopback address at a free port, with a config file of its own (no persistence,
/// anonymous clients), and stopped when the object goes. Tests QSKIP with a clear message only
/// when the mosquitto program is not installed.

#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <chrono>
#include <thread>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace rotortwin::test
{

class LoopbackBroker
{
public:
  static QString program()
  {
    return QStandardPaths::findExecutable(
      "mosquitto", { "/usr/sbin", "/usr/bin", "/usr/local/sbin", "/usr/local/bin" });
  }

  /// A TCP port nobody listens on now (bound to port 0 on 127.0.0.1, then released).
  static int freePort()
  {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    return ntohs(a.sin_port);
  }

  static bool accepts(int port)
  {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons(static_cast<uint16_t>(port));
    const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    ::close(fd);
    return ok;
  }

  /// Start the broker; returns false (with error()) when it does not come up within 10 s.
  bool start()
  {
    m_port = freePort();
    const QString config = m_dir.filePath("mosquitto.conf");
    QFile f(config);
    if (!f.open(QIODevice::WriteOnly))
      return false;
    f.write(QString("listener %1 127.0.0.1\nallow_anonymous true\npersistence false\n"
                    "max_queued_messages 100000\n")
              .arg(m_port)
              .toUtf8());
    f.close();
    m_process.setProcessChannelMode(QProcess::MergedChannels);
    m_process.start(program(), { "-c", config });
    if (!m_process.waitForStarted(5000))
      return false;
    for (int i = 0; i < 200; ++i)
    {
      if (accepts(m_port))
        return true;
      if (m_process.state() != QProcess::Running)
        return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  int port() const { return m_port; }
  QString output() { return QString::fromUtf8(m_process.readAll()); }

  void stop()
  {
    if (m_process.state() == QProcess::Running)
    {
      m_process.terminate();
      if (!m_process.waitForFinished(5000))
        m_process.kill();
      m_process.waitForFinished(2000);
    }
  }

  ~LoopbackBroker() { stop(); }

private:
  QTemporaryDir m_dir;
  QProcess m_process;
  int m_port = 0;
};

} // namespace rotortwin::test

/// Start a broker in `broker` or skip the test (mosquitto missing) or fail (it would not start).
#define RT_START_BROKER(broker)                                                                    \
  do                                                                                               \
  {                                                                                                \
    if (rotortwin::test::LoopbackBroker::program().isEmpty())                                      \
      QSKIP("the mosquitto broker is not installed (Debian package mosquitto; "                    \
            "scripts/setup.sh installs it)");                                                      \
    QVERIFY2((broker).start(), qPrintable("mosquitto did not start: " + (broker).output()));       \
  } while (0)
