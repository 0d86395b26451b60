#pragma once
/// Live tuning: recomputes the steady-state model response on a worker thread while a stiffness
/// or damping slider moves. Requests coalesce: while one computation runs, only the latest
/// request is kept (each new one replaces it), so the views follow the slider with at most one
/// computation in flight and one waiting, never a backlog. The computations share one
/// SteadyStateSession, so an edit reuses the reduced model of the previous one (rebuilt only
/// when the rotor's structure changes).

#include "workbench/SteadyStateModel.h"

#include <QFutureWatcher>
#include <QObject>

#include <memory>
#include <optional>

namespace rotortwin::workbench
{

class LiveTuner : public QObject
{
  Q_OBJECT

public:
  explicit LiveTuner(QObject* parent = nullptr);
  ~LiveTuner() override;

  /// Queue a computation (replaces any request still waiting).
  void request(SteadyStateRequest request);
  bool isBusy() const { return m_running; }
  /// Requests accepted, computations started, and requests replaced before they ran.
  int requestCount() const { return m_requests; }
  int computeCount() const { return m_computes; }
  int droppedCount() const { return m_dropped; }
  /// Reduced models built so far (the first request and each structure change).
  int modelBuildCount() const { return m_session->buildCount(); }
  /// Block until idle (tests, shutdown).
  void waitIdle();

Q_SIGNALS:
  void resultReady(const rotortwin::workbench::SteadyStateResult& result);

private:
  void start(SteadyStateRequest request);
  void finished();

  std::unique_ptr<SteadyStateSession> m_session;
  QFutureWatcher<SteadyStateResult> m_watcher;
  std::optional<SteadyStateRequest> m_pending;
  bool m_running = false;
  int m_requests = 0;
  int m_computes = 0;
  int m_dropped = 0;
};

} // namespace rotortwin::workbench
