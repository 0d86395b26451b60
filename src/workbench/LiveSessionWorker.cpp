#include "workbench/LiveSessionWorker.h"

#include "io/LiveChannels.h"
#include "io/ReplaySource.h"
#include "io/RigLogReader.h"
#include "io/StreamSession.h"
#include "model/Mesh.h"
#include "signal/OrderTracking.h"
#include "signal/RollingSpectrum.h"
#include "twin/LiveTwinStream.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace rotortwin::workbench
{

namespace
{
constexpr double kMicro = 1e6;

QString tr(const char* text)
{
  return QCoreApplication::translate("rotortwin::workbench::LiveSessionWorker", text);
}

/// Min/max decimation of the newest samples to at most `points` values (pairs per bucket).
views::TraceChannel decimated(const QString& name,
                              const QString& unit,
                              const std::deque<double>& samples,
                              double fs,
                              double endTimeS,
                              double scale,
                              std::size_t points)
{
  views::TraceChannel c;
  c.name = name;
  c.unit = unit;
  const std::size_t n = samples.size();
  const double startS = endTimeS - static_cast<double>(n) / fs;
  if (n <= points)
  {
    c.sampleRateHz = fs;
    c.startOffsetS = startS;
    c.samples.reserve(n);
    for (double v : samples)
      c.samples.push_back(v * scale);
    return c;
  }
  const std::size_t bucket = (2 * n + points - 1) / points;
  c.sampleRateHz = 2.0 * fs / static_cast<double>(bucket);
  c.startOffsetS = startS;
  for (std::size_t i = 0; i + bucket <= n; i += bucket)
  {
    double lo = samples[i], hi = samples[i];
    for (std::size_t k = i; k < i + bucket; ++k)
    {
      lo = std::min(lo, samples[k]);
      hi = std::max(hi, samples[k]);
    }
    c.samples.push_back(lo * scale);
    c.samples.push_back(hi * scale);
  }
  return c;
}

/// Keep every k-th point so that at most `cap` remain (newest kept).
template<class T>
std::vector<T> thinned(const std::vector<T>& v, std::size_t cap)
{
  if (v.size() <= cap)
    return v;
  const std::size_t step = (v.size() + cap - 1) / cap;
  std::vector<T> out;
  for (std::size_t i = (v.size() - 1) % step; i < v.size(); i += step)
    out.push_back(v[i]);
  return out;
}
} // namespace

struct LiveSessionWorker::State
{
  model::Rotor rotor;
  LiveSessionSettings settings;
  LiveSessionWorker::SourceFactory factory;
  std::mutex sessionMutex;
  std::unique_ptr<io::StreamSession> session;
  std::atomic<bool> stop{ false };

  // The live twin's pipeline, the same as rotortwin-cli live's (channel roles, revolution
  // tracker, tracking twin).
  std::unique_ptr<twin::LiveTwinStream> stream;
  std::size_t notesSaid = 0;
  bool hasTwin = false;
  QString twinNote;

  // Per channel set (a copy of the stream's roles, for the views).
  bool haveRoles = false;
  std::vector<io::StreamChannel> channels;
  io::LiveChannelRoles roles;
  std::vector<signal::RollingSpectrum> spectra;
  std::vector<int> modelIndex; ///< stream probe -> model probe (-1: not in the model)
  double rateHz = 0.0;

  // History for the views.
  std::vector<std::deque<double>> traceSamples; ///< probes, then the keyphasor
  double traceEndS = 0.0;
  /// Bode points: the vector mean of the 1X of the revolutions in each kBodeBinRpm speed bin
  /// (bin -> sum of phasors [m], revolutions, sum of speeds), measured and twin.
  struct BodeBin
  {
    std::complex<double> sum;
    int count = 0;
    double speedSum = 0.0;
  };
  static constexpr double kBodeBinRpm = 5.0;
  std::vector<std::map<long, BodeBin>> bodeMeasured, bodeTwin;
  /// The Bode points of probes that left the stream (a channel that disappeared), by name:
  /// still shown, and continued when the channel comes back.
  std::map<std::string, std::pair<std::map<long, BodeBin>, std::map<long, BodeBin>>> bodeRetired;
  std::vector<std::vector<double>> residualTime, residualValue;
  std::vector<double> thresholdsM;
  std::vector<std::deque<std::pair<double, std::vector<double>>>> waterfallRows;
  std::vector<double> waterfallFrequencyHz;
  std::vector<signal::Spectrum> latestSpectrum;
  signal::TrackedRevolution lastRevolution;
  bool haveRevolution = false;
  std::vector<sim::estimation::StationDeflection> stations;
  QStringList unbalance;
  QStringList messages, findings;
  std::uint64_t revolutions = 0;
  double speedRpm = 0.0;
  std::chrono::steady_clock::time_point newestBlockTaken{};
  bool ended = false;

  // Shaft for the 3D view.
  bool hasShaft = false;
  views::ShaftGeometry geometry;
  std::vector<double> nodePositionsM;
};

LiveSessionWorker::LiveSessionWorker(model::Rotor rotor,
                                     SourceFactory source,
                                     LiveSessionSettings settings)
  : m_state(std::make_unique<State>())
{
  m_state->rotor = std::move(rotor);
  m_state->settings = settings;
  m_state->factory = std::move(source);
}

LiveSessionWorker::~LiveSessionWorker()
{
  stop();
  if (m_thread.joinable())
    m_thread.join();
}

LiveSessionWorker::SourceFactory LiveSessionWorker::replayFactory(const QString& path,
                                                                  double speedFactor)
{
  return [path, speedFactor]() -> std::unique_ptr<io::SampleSource>
  {
    io::ReadOptions options;
    options.skipUnsupported = true;
    io::ReplaySettings rs;
    rs.speedFactor = speedFactor;
    return std::make_unique<io::ReplaySource>(io::readRigLog(path.toStdString(), options), rs);
  };
}

void LiveSessionWorker::start()
{
  m_thread = std::thread([this] { run(); });
}

void LiveSessionWorker::stop()
{
  m_state->stop = true;
  std::lock_guard lock(m_state->sessionMutex);
  if (m_state->session)
    m_state->session->stop();
}

bool LiveSessionWorker::takeSnapshot(LiveSnapshot& out, std::uint64_t version)
{
  std::lock_guard lock(m_mutex);
  if (m_snapshot.version == version)
    return false;
  out = m_snapshot;
  m_snapshot.newMessages.clear();
  m_snapshot.newFindings.clear();
  return true;
}

namespace
{
QString gramMm(double kgM)
{
  return QString::number(kgM * 1e6, 'f', 1);
}
} // namespace

void LiveSessionWorker::run()
{
  State& s = *m_state;
  auto last = std::chrono::steady_clock::time_point{};
  QString lastError;
  auto publish = [&](bool force)
  {
    const auto now = std::chrono::steady_clock::now();
    if (!force && now - last < std::chrono::milliseconds(40))
      return;
    last = now;
    LiveSnapshot snap;
    snap.running = !s.ended;
    snap.ended = s.ended;
    static const io::StreamStatistics none;
    const auto& stats = s.session ? s.session->monitor().statistics() : none;
    snap.revolutions = s.revolutions;
    snap.blocks = stats.blocksTaken;
    snap.blocksDropped = stats.blocksDropped;
    snap.speedRpm = s.speedRpm;
    snap.newestBlockTaken = s.newestBlockTaken;
    snap.status = tr("%1 rpm, %2 revolutions, %3 blocks (%4 lost, %5 late), %6 stall(s)")
                    .arg(s.speedRpm, 0, 'f', 1)
                    .arg(s.revolutions)
                    .arg(stats.blocksTaken)
                    .arg(stats.blocksDropped)
                    .arg(stats.blocksLate)
                    .arg(stats.stalls);
    if (!s.twinNote.isEmpty())
      snap.status += QStringLiteral(" - ") + s.twinNote;
    snap.unbalance = s.unbalance;
    // Time traces.
    snap.traces.quantity = tr("Displacement");
    for (std::size_t p = 0; p < s.traceSamples.size() && s.rateHz > 0.0; ++p)
    {
      const bool kp = p == s.roles.probeNames.size();
      const QString name = kp ? QString::fromStdString(s.channels[s.roles.keyphasor].name)
                              : QString::fromStdString(s.roles.probeNames[p]);
      auto c = decimated(name,
                         kp ? QString::fromStdString(s.channels[s.roles.keyphasor].unit)
                            : QStringLiteral("µm"),
                         s.traceSamples[p],
                         s.rateHz,
                         s.traceEndS,
                         kp ? 1.0 : s.roles.metresPerUnit[p] * kMicro,
                         kTracePoints);
      c.rightAxis = kp;
      snap.traces.channels.push_back(std::move(c));
    }
    if (snap.traces.channels.empty())
      snap.traces.emptyNote = tr("Waiting for samples");
    // Orbits: one per model station with two probes the stream carries (the last revolution,
    // x horizontal and y vertical from the probes' angles).
    if (s.haveRevolution)
    {
      std::map<double, std::vector<std::size_t>> byStation;
      for (std::size_t p = 0; p < s.modelIndex.size(); ++p)
        if (s.modelIndex[p] >= 0)
          byStation[s.rotor.probes[static_cast<std::size_t>(s.modelIndex[p])].positionM].push_back(
            p);
      for (const auto& [z, probes] : byStation)
      {
        if (probes.size() < 2 || s.lastRevolution.waveformsM.size() <= probes[1])
          continue;
        const double a =
          s.rotor.probes[static_cast<std::size_t>(s.modelIndex[probes[0]])].angleDeg * M_PI / 180.0;
        const double b =
          s.rotor.probes[static_cast<std::size_t>(s.modelIndex[probes[1]])].angleDeg * M_PI / 180.0;
        const double det = std::cos(a) * std::sin(b) - std::sin(a) * std::cos(b);
        if (std::abs(det) < 0.05)
          continue;
        views::OrbitCurve c;
        c.name = QStringLiteral("%1/%2").arg(QString::fromStdString(s.roles.probeNames[probes[0]]),
                                             QString::fromStdString(s.roles.probeNames[probes[1]]));
        c.group = QStringLiteral("z = %1 m").arg(z, 0, 'f', 3);
        const auto& ra = s.lastRevolution.waveformsM[probes[0]];
        const auto& rb = s.lastRevolution.waveformsM[probes[1]];
        for (std::size_t k = 0; k < ra.size(); ++k)
        {
          // r_a = x cos a + y sin a, r_b = x cos b + y sin b.
          c.x.push_back((ra[k] * std::sin(b) - rb[k] * std::sin(a)) / det * kMicro);
          c.y.push_back((rb[k] * std::cos(a) - ra[k] * std::cos(b)) / det * kMicro);
        }
        c.keyphasorIndices = { 0 };
        snap.orbits.curves.push_back(std::move(c));
      }
    }
    // Spectrum and waterfall.
    snap.spectrum.runningSpeedHz = s.speedRpm / 60.0;
    snap.spectrum.harmonicCount = 4;
    for (std::size_t p = 0; p < s.latestSpectrum.size(); ++p)
    {
      if (s.latestSpectrum[p].values.empty())
        continue;
      views::SpectrumCurve c;
      c.name = QString::fromStdString(s.roles.probeNames[p]);
      c.frequencyHz = s.latestSpectrum[p].frequencyHz;
      c.amplitude = s.latestSpectrum[p].values;
      snap.spectrum.curves.push_back(std::move(c));
    }
    for (std::size_t p = 0; p < s.waterfallRows.size(); ++p)
    {
      if (s.waterfallRows[p].empty())
        continue;
      views::WaterfallData w;
      w.name = QString::fromStdString(s.roles.probeNames[p]);
      w.rowTitle = tr("Time [s]");
      w.frequencyHz = s.waterfallFrequencyHz;
      for (const auto& [t, a] : s.waterfallRows[p])
      {
        w.rows.push_back(t);
        w.amplitude.push_back(a);
      }
      snap.waterfalls.push_back(std::move(w));
    }
    // Bode: measured 1X per speed bin, the twin at the same speeds.
    auto curve =
      [](const std::map<long, State::BodeBin>& bins, QString name, views::CurveOrigin origin)
    {
      views::VectorCurve c;
      c.name = std::move(name);
      c.origin = origin;
      for (const auto& [bin, b] : bins)
      {
        const auto mean = b.sum / static_cast<double>(b.count);
        c.speedRpm.push_back(b.speedSum / b.count);
        c.amplitude.push_back(std::abs(mean) * kMicro);
        c.phaseLagDeg.push_back(signal::phaseLagDegOf(mean));
      }
      return c;
    };
    for (std::size_t p = 0; p < s.bodeMeasured.size(); ++p)
      snap.bode.curves.push_back(curve(s.bodeMeasured[p],
                                       QString::fromStdString(s.roles.probeNames[p]),
                                       views::CurveOrigin::Measured));
    for (std::size_t p = 0; p < s.bodeTwin.size(); ++p)
      if (!s.bodeTwin[p].empty())
        snap.bode.curves.push_back(
          curve(s.bodeTwin[p],
                tr("%1 twin").arg(QString::fromStdString(s.roles.probeNames[p])),
                views::CurveOrigin::Model));
    for (const auto& [name, bins] : s.bodeRetired)
    {
      snap.bode.curves.push_back(
        curve(bins.first, QString::fromStdString(name), views::CurveOrigin::Measured));
      if (!bins.second.empty())
        snap.bode.curves.push_back(curve(
          bins.second, tr("%1 twin").arg(QString::fromStdString(name)), views::CurveOrigin::Model));
    }
    // Residual strip chart with the learned thresholds.
    snap.residuals.quantity = tr("1X residual |measured - twin|");
    snap.residuals.windowS = s.settings.residualWindowS;
    snap.residuals.emptyNote = s.hasTwin ? tr("Waiting for revolutions") : s.twinNote;
    for (std::size_t p = 0; p < s.residualTime.size(); ++p)
    {
      views::StripCurve c;
      c.name = QString::fromStdString(s.roles.probeNames[p]);
      // The window only: the newest points within residualWindowS.
      const auto& t = s.residualTime[p];
      const auto first = std::lower_bound(
        t.begin(), t.end(), t.empty() ? 0.0 : t.back() - s.settings.residualWindowS);
      const auto offset = static_cast<std::size_t>(first - t.begin());
      c.timeS.assign(first, t.end());
      c.value.assign(s.residualValue[p].begin() + static_cast<std::ptrdiff_t>(offset),
                     s.residualValue[p].end());
      c.timeS = thinned(c.timeS, kTracePoints);
      c.value = thinned(c.value, kTracePoints);
      c.limit = p < s.thresholdsM.size() ? s.thresholdsM[p] * kMicro : std::nan("");
      snap.residuals.curves.push_back(std::move(c));
    }
    // 3D shaft: 1X deflection measured at the probe stations and estimated at the disks and
    // bearings, linear between them.
    if (s.hasShaft && s.haveRevolution)
    {
      std::map<double, std::pair<std::complex<double>, std::complex<double>>> points;
      std::map<double, std::vector<std::size_t>> byStation;
      for (std::size_t p = 0; p < s.modelIndex.size(); ++p)
        if (s.modelIndex[p] >= 0)
          byStation[s.rotor.probes[static_cast<std::size_t>(s.modelIndex[p])].positionM].push_back(
            p);
      for (const auto& [z, probes] : byStation)
      {
        if (probes.size() < 2)
          continue;
        const double a =
          s.rotor.probes[static_cast<std::size_t>(s.modelIndex[probes[0]])].angleDeg * M_PI / 180.0;
        const double b =
          s.rotor.probes[static_cast<std::size_t>(s.modelIndex[probes[1]])].angleDeg * M_PI / 180.0;
        const double det = std::cos(a) * std::sin(b) - std::sin(a) * std::cos(b);
        if (std::abs(det) < 0.05)
          continue;
        const auto ra = s.lastRevolution.vectors.oneX[probes[0]];
        const auto rb = s.lastRevolution.vectors.oneX[probes[1]];
        points[z] = { (ra * std::sin(b) - rb * std::sin(a)) / det,
                      (rb * std::cos(a) - ra * std::cos(b)) / det };
      }
      for (const auto& st : s.stations)
        if (!points.count(st.positionM))
          points[st.positionM] = { st.x, st.y };
      if (!points.empty())
      {
        snap.hasShaft = true;
        snap.shaftGeometry = s.geometry;
        auto& m = snap.shaftMotion;
        m.kind = views::ShaftMotion::Kind::Harmonic;
        m.frequencyHz = s.speedRpm / 60.0;
        m.label = s.hasTwin
                    ? tr("1X deflection at %1 rpm: measured at the probes, estimated at the "
                         "disks and bearings, linear between")
                        .arg(s.speedRpm, 0, 'f', 0)
                    : tr("1X deflection at %1 rpm measured at the probes, linear between")
                        .arg(s.speedRpm, 0, 'f', 0);
        for (double z : s.nodePositionsM)
        {
          auto hi = points.lower_bound(z);
          std::pair<std::complex<double>, std::complex<double>> v;
          if (hi == points.end())
            v = std::prev(hi)->second;
          else if (hi == points.begin() || hi->first == z)
            v = hi->second;
          else
          {
            const auto lo = std::prev(hi);
            const double f = (z - lo->first) / (hi->first - lo->first);
            v = { lo->second.first + f * (hi->second.first - lo->second.first),
                  lo->second.second + f * (hi->second.second - lo->second.second) };
          }
          m.x.push_back(v.first);
          m.y.push_back(v.second);
        }
      }
    }
    std::lock_guard lock(m_mutex);
    snap.version = m_snapshot.version + 1;
    snap.newMessages = m_snapshot.newMessages + s.messages;
    snap.newFindings = m_snapshot.newFindings + s.findings;
    s.messages.clear();
    s.findings.clear();
    m_snapshot = std::move(snap);
  };

  // The shaft and the tracking twin (the twin's influence table takes a moment: said).
  try
  {
    const model::Mesh mesh = model::buildMesh(s.rotor);
    s.geometry = views::ShaftGeometry::fromRotor(s.rotor, mesh);
    s.nodePositionsM = mesh.nodePositionsM;
    s.hasShaft = true;
  }
  catch (const std::exception&)
  {
  }
  s.messages << tr("Building the tracking twin...");
  publish(true);
  twin::LiveStreamSettings streamSettings;
  streamSettings.keepWaveforms = true; // the orbits
  streamSettings.twin.learningS = s.settings.learningS;
  try
  {
    s.stream = std::make_unique<twin::LiveTwinStream>(s.rotor, streamSettings);
  }
  catch (const std::exception& e)
  {
    s.twinNote = tr("no tracking twin (%1)").arg(QString::fromUtf8(e.what()));
    s.messages << s.twinNote;
    streamSettings.tracking = false;
    s.stream = std::make_unique<twin::LiveTwinStream>(s.rotor, streamSettings);
  }
  s.hasTwin = s.stream->twin() != nullptr;
  if (s.hasTwin)
    s.messages << tr("Tracking twin ready: it learns the healthy run for the first %1 s")
                    .arg(s.settings.learningS);
  else if (s.twinNote.isEmpty() && !s.stream->notes().empty())
    s.twinNote = tr("no tracking twin (%1)").arg(QString::fromStdString(s.stream->notes().front()));
  auto sayNotes = [&]
  {
    for (; s.notesSaid < s.stream->notes().size(); ++s.notesSaid)
      s.messages << QString::fromStdString(s.stream->notes()[s.notesSaid]);
  };
  sayNotes();

  try
  {
    io::StreamMonitorSettings monitor;
    monitor.stallAfterS = s.settings.stallAfterS;
    auto session = std::make_unique<io::StreamSession>(s.factory(), s.settings.recordPath, monitor);
    s.messages << tr("Source: %1").arg(QString::fromStdString(session->source().description()));
    if (!s.settings.recordPath.empty())
      s.messages << tr("Recording to %1").arg(QString::fromStdString(s.settings.recordPath));
    std::lock_guard lock(s.sessionMutex);
    s.session = std::move(session);
    if (s.stop)
      s.session->stop();
  }
  catch (const std::exception& e)
  {
    s.messages << tr("The session could not start: %1").arg(QString::fromUtf8(e.what()));
    s.ended = true;
    publish(true);
    m_finished = true;
    return;
  }

  const double traceWindow = s.settings.traceWindowS;
  while (true)
  {
    io::StreamPoll p;
    try
    {
      p = s.session->poll(std::chrono::milliseconds(20));
    }
    catch (const std::exception& e)
    {
      s.messages << tr("Recording stopped: %1").arg(QString::fromUtf8(e.what()));
      s.session->stop();
      continue;
    }
    for (const auto& e : p.events)
      s.messages << QString::fromStdString(e.message);
    if (p.status == io::SourceStatus::Ended)
      break;
    if (p.status != io::SourceStatus::Block)
    {
      // Idle: only events are news (a stall, a notice); the throttle stays free for blocks.
      if (!s.messages.isEmpty())
        publish(false);
      continue;
    }
    const io::SampleBlock& b = p.block;
    s.newestBlockTaken = std::chrono::steady_clock::now();
    try
    {
      twin::LiveStreamStep step = s.stream->push(b, p.continuesPrevious);
      lastError.clear();
      if (step.channelsChanged || !s.haveRoles || b.sampleRateHz != s.rateHz)
      {
        const bool channelsChanged = step.channelsChanged || !s.haveRoles;
        const bool rateChanged = b.sampleRateHz != s.rateHz;
        s.channels = b.channels;
        s.rateHz = b.sampleRateHz;
        if (channelsChanged)
        {
          // The history of each probe that is still there is kept (a channel that disappears
          // or appears loses nothing the views had for the others); it goes by probe name.
          const std::vector<std::string> oldNames = s.roles.probeNames;
          s.roles = s.stream->roles();
          s.haveRoles = true;
          const std::size_t n = s.roles.probeNames.size();
          s.modelIndex.assign(n, -1);
          for (std::size_t q = 0; q < n; ++q)
            for (std::size_t m = 0; m < s.rotor.probes.size(); ++m)
              if (s.rotor.probes[m].name == s.roles.probeNames[q])
                s.modelIndex[q] = static_cast<int>(m);
          auto carry = [&](auto& history, auto none)
          {
            std::remove_reference_t<decltype(history)> kept(n, none);
            for (std::size_t q = 0; q < n; ++q)
            {
              const auto old = std::find(oldNames.begin(), oldNames.end(), s.roles.probeNames[q]);
              const auto k = static_cast<std::size_t>(old - oldNames.begin());
              if (old != oldNames.end() && k < history.size())
                kept[q] = std::move(history[k]);
            }
            history = std::move(kept);
          };
          for (std::size_t k = 0; k < oldNames.size() && k < s.bodeMeasured.size(); ++k)
            if (std::find(s.roles.probeNames.begin(), s.roles.probeNames.end(), oldNames[k]) ==
                s.roles.probeNames.end())
              s.bodeRetired[oldNames[k]] = { std::move(s.bodeMeasured[k]),
                                             std::move(s.bodeTwin[k]) };
          carry(s.bodeMeasured, std::map<long, State::BodeBin>{});
          carry(s.bodeTwin, std::map<long, State::BodeBin>{});
          for (std::size_t q = 0; q < n; ++q)
            if (const auto back = s.bodeRetired.find(s.roles.probeNames[q]);
                back != s.bodeRetired.end())
            {
              s.bodeMeasured[q] = std::move(back->second.first);
              s.bodeTwin[q] = std::move(back->second.second);
              s.bodeRetired.erase(back);
            }
          carry(s.residualTime, std::vector<double>{});
          carry(s.residualValue, std::vector<double>{});
          carry(s.thresholdsM, std::nan(""));
          carry(s.waterfallRows, std::deque<std::pair<double, std::vector<double>>>{});
          carry(s.latestSpectrum, signal::Spectrum{});
          s.traceSamples.assign(n + 1, {});
          s.haveRevolution = false;
          for (const auto& o : s.roles.others)
            s.messages << tr("Channel %1 is neither the keyphasor nor a displacement probe: shown "
                             "nowhere")
                            .arg(QString::fromStdString(o));
        }
        if (rateChanged)
        {
          // Another rate: another frequency grid; the waterfall starts again.
          for (auto& rows : s.waterfallRows)
            rows.clear();
        }
        s.spectra.clear();
        for (std::size_t q = 0; q < s.roles.probeNames.size(); ++q)
        {
          signal::RollingSpectrumSettings rs;
          rs.segmentLength = b.sampleRateHz >= 8192.0 ? 8192 : 2048;
          rs.scale = s.roles.metresPerUnit[q] * kMicro;
          rs.unit = "µm pk";
          s.spectra.emplace_back(rs);
        }
      }
      // Traces: the newest traceWindow seconds.
      const auto keep = static_cast<std::size_t>(traceWindow * b.sampleRateHz);
      for (std::size_t q = 0; q <= s.roles.probes.size(); ++q)
      {
        const auto& src =
          b.samples[q < s.roles.probes.size() ? s.roles.probes[q] : s.roles.keyphasor];
        auto& d = s.traceSamples[q];
        if (!p.continuesPrevious)
          d.clear();
        d.insert(d.end(), src.begin(), src.end());
        while (d.size() > keep)
          d.pop_front();
      }
      s.traceEndS = b.endTimeS();
      for (std::size_t q = 0; q < s.spectra.size(); ++q)
        for (auto& ts : s.spectra[q].push(b.firstSampleTimeS,
                                          b.sampleRateHz,
                                          b.samples[s.roles.probes[q]],
                                          p.continuesPrevious))
        {
          s.waterfallFrequencyHz = ts.spectrum.frequencyHz;
          s.waterfallRows[q].emplace_back(ts.endTimeS, ts.spectrum.values);
          while (s.waterfallRows[q].size() > kWaterfallRows)
            s.waterfallRows[q].pop_front();
          s.latestSpectrum[q] = std::move(ts.spectrum);
        }
      for (auto& out : step.revolutions)
      {
        auto& rev = out.revolution;
        if (s.settings.onRevolution)
          s.settings.onRevolution(out);
        ++s.revolutions;
        s.speedRpm = rev.vectors.speedRpm;
        const std::size_t n = rev.vectors.probes.size();
        const long bin = std::lround(rev.vectors.speedRpm / State::kBodeBinRpm);
        for (std::size_t q = 0; q < n; ++q)
        {
          auto& b = s.bodeMeasured[q][bin];
          b.sum += rev.vectors.oneX[q];
          ++b.count;
          b.speedSum += rev.vectors.speedRpm;
        }
        if (out.tracked)
        {
          const twin::LiveTwinRevolution& t = *out.tracked;
          for (const auto& r : t.probes)
            for (std::size_t q = 0; q < n; ++q)
            {
              if (s.roles.probeNames[q] != r.probe)
                continue;
              auto& b = s.bodeTwin[q][bin];
              b.sum += r.twinOneXM;
              ++b.count;
              b.speedSum += rev.vectors.speedRpm;
              if (r.measured)
              {
                s.residualTime[q].push_back(rev.vectors.timeS);
                s.residualValue[q].push_back(r.oneXResidualM * kMicro);
                s.thresholdsM[q] = r.oneXThresholdM;
              }
            }
          s.unbalance.clear();
          for (const auto& pl : t.planes)
            s.unbalance << tr("%1: %2 g mm at %3 deg (std %4 g mm)")
                             .arg(QString::fromStdString(pl.plane))
                             .arg(gramMm(pl.magnitudeKgM))
                             .arg(pl.angleDeg, 0, 'f', 1)
                             .arg(gramMm(pl.stdKgM));
          s.stations = t.stations;
          for (const auto& f : t.findings)
          {
            const QString text = tr("%1 s: %2 at %3 (onset %4 s): %5")
                                   .arg(f.timeS, 0, 'f', 2)
                                   .arg(QString::fromStdString(f.kind))
                                   .arg(QString::fromStdString(f.location))
                                   .arg(f.onsetTimeS, 0, 'f', 2)
                                   .arg(QString::fromStdString(f.evidence));
            s.findings << text;
            s.messages << text;
          }
        }
        s.lastRevolution = std::move(rev);
        s.haveRevolution = true;
      }
      sayNotes();
    }
    catch (const std::exception& e)
    {
      // Said once per cause (a stream without a keyphasor fails at every block).
      const QString text = QString::fromUtf8(e.what());
      if (text != lastError)
        s.messages
          << tr("Block at %1 s not processed: %2").arg(b.firstSampleTimeS, 0, 'f', 3).arg(text);
      lastError = text;
      s.haveRoles = false;
    }
    publish(false);
  }
  s.ended = true;
  publish(true);
  m_finished = true;
}

} // namespace rotortwin::workbench
