#pragma once
/// Live tuning: recomputes the steady-state model response on a worker while a stiffness or
/// damping slider moves, through the workbench's one JobRunner. Requests coalesce: while one
/// computation runs, only the latest request is kept (each new one replaces it), so the views
/// follow the slider with at most one computation in flight and one waiting, never a backlog.
/// The computations share one SteadyStateSession, so an edit reuses the reduced model of the
/// previous one (rebuilt only when the rotor's structure changes); the session is not
/// thread-safe, so a computation starts only once the worker of the one before has returned,
/// a cancelled one's included. cancel() drops the waiting request and the running
/// computation's result (it is never shown); the computation itself has no step to stop at and
/// ends on its own (tens of milliseconds on the RK 4 model).

#include "workbench/JobRunner.h"
#include "workbench/SteadyStateModel.h"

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
  /// Forget the waiting request and the running computation's result.
  void cancel();
  /// A computation's worker has not returned, or a request waits.
  bool isBusy() const { return m_runner.activeWorkers() > 0 || m_pending.has_value(); }
  /// Requests accepted, computations started, and requests replaced before they ran.
  int requestCount() const { return m_requests; }
  int computeCount() const { return m_computes; }
  int droppedCount() const { return m_dropped; }
  /// Reduced models built so far (the first request and each structure change).
  int modelBuildCount() const { return m_session->buildCount(); }
  /// Wait in a local event loop (the window keeps painting) until idle (tests, shutdown).
  void waitIdle();

Q_SIGNALS:
  void resultReady(const rotortwin::workbench::SteadyStateResult& result);

private:
  void start(SteadyStateRequest request);
  void workerReturned();

  JobRunner m_runner;
  /// Shared with the running computation, which may outlive a cancel or this object.
  std::shared_ptr<SteadyStateSession> m_session;
  std::optional<SteadyStateRequest> m_pending;
  int m_requests = 0;
  int m_computes = 0;
  int m_dropped = 0;
};

} // namespace rotortwin::workbench
