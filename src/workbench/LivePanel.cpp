#include "workbench/LivePanel.h"

#include "io/MqttStream.h"
#include "io/ReplaySource.h"
#include "io/RigLogReader.h"
#include "views/BodeView.h"
#include "views/OrbitView.h"
#include "views/SpectrumView.h"
#include "views/StripChartView.h"
#include "views/ThreadedShaftView.h"
#include "views/TimeTraceView.h"
#include "views/WaterfallView.h"
#include "workbench/InstallLocations.h"
#include "workbench/ProjectDocument.h"
#include "workbench/SoundCardSource.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <chrono>

namespace rotortwin::workbench
{

namespace
{
enum Tab
{
  TabTraces,
  TabOrbits,
  TabSpectrum,
  TabWaterfall,
  TabBode,
  TabResiduals,
  TabShaft,
  TabFindings,
  TabCount
};
} // namespace

LivePanel::LivePanel(ProjectDocument* document, QWidget* parent)
  : QWidget(parent)
  , m_document(document)
{
  setObjectName(QStringLiteral("livePanel"));
  buildUi();
  retranslate();
  refreshSoundInputs();
  updateButtons();
  m_timer = new QTimer(this);
  m_timer->setInterval(kDrawIntervalMs);
  connect(m_timer, &QTimer::timeout, this, &LivePanel::onTimer);
}

LivePanel::~LivePanel()
{
  if (m_worker)
    m_worker->stop();
  m_worker.reset();
}

void LivePanel::buildUi()
{
  auto* root = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  m_sourceKind = new QComboBox(this);
  m_sourceKind->setObjectName(QStringLiteral("liveSourceKind"));
  m_sourceKind->addItems({ QString(), QString(), QString() });
  m_sourceStack = new QStackedWidget(this);

  auto* replay = new QWidget(m_sourceStack);
  auto* rl = new QHBoxLayout(replay);
  rl->setContentsMargins(0, 0, 0, 0);
  m_replayPath = new QLineEdit(replay);
  m_replayPath->setObjectName(QStringLiteral("liveReplayPath"));
  m_replayPath->setText(QDir(InstallLocations::modelsDirectory())
                          .filePath(QStringLiteral("rk4-thesis-simulated-sample.csv")));
  m_replayBrowse = new QPushButton(replay);
  m_replaySpeed = new QDoubleSpinBox(replay);
  m_replaySpeed->setObjectName(QStringLiteral("liveReplaySpeed"));
  m_replaySpeed->setRange(0.1, 1000.0);
  m_replaySpeed->setDecimals(1);
  m_replaySpeed->setValue(1.0);
  rl->addWidget(m_replayPath, 1);
  rl->addWidget(m_replayBrowse);
  rl->addWidget(m_replaySpeed);
  connect(m_replayBrowse,
          &QPushButton::clicked,
          this,
          [this]
          {
            const QString path = QFileDialog::getOpenFileName(
              this, m_labels[0]->text(), QFileInfo(m_replayPath->text()).absolutePath());
            if (!path.isEmpty())
              m_replayPath->setText(path);
          });

  auto* mqtt = new QWidget(m_sourceStack);
  auto* ml = new QHBoxLayout(mqtt);
  ml->setContentsMargins(0, 0, 0, 0);
  m_mqttUrl = new QLineEdit(mqtt);
  m_mqttUrl->setObjectName(QStringLiteral("liveMqttUrl"));
  m_mqttUrl->setText(QStringLiteral("mqtt://localhost:1883/rig/rk4"));
  ml->addWidget(m_mqttUrl);

  auto* sound = new QWidget(m_sourceStack);
  auto* sl = new QHBoxLayout(sound);
  sl->setContentsMargins(0, 0, 0, 0);
  m_soundDevice = new QComboBox(sound);
  m_soundDevice->setObjectName(QStringLiteral("liveSoundDevice"));
  m_sensitivity = new QDoubleSpinBox(sound);
  m_sensitivity->setObjectName(QStringLiteral("liveSensitivity"));
  m_sensitivity->setRange(0.001, 1000.0);
  m_sensitivity->setDecimals(3);
  m_sensitivity->setValue(1.0);
  m_soundNote = new QLabel(sound);
  m_soundNote->setObjectName(QStringLiteral("liveSoundNote"));
  m_soundNote->setWordWrap(true);
  sl->addWidget(m_soundDevice, 1);
  sl->addWidget(m_sensitivity);
  sl->addWidget(m_soundNote, 1);

  m_sourceStack->addWidget(replay);
  m_sourceStack->addWidget(mqtt);
  m_sourceStack->addWidget(sound);
  connect(m_sourceKind,
          &QComboBox::currentIndexChanged,
          this,
          [this](int i)
          {
            m_sourceStack->setCurrentIndex(i);
            if (i == SoundCard)
              refreshSoundInputs();
            updateButtons();
          });

  auto* recordRow = new QWidget(this);
  auto* rr = new QHBoxLayout(recordRow);
  rr->setContentsMargins(0, 0, 0, 0);
  m_record = new QCheckBox(recordRow);
  m_record->setObjectName(QStringLiteral("liveRecord"));
  m_recordPath = new QLineEdit(recordRow);
  m_recordPath->setObjectName(QStringLiteral("liveRecordPath"));
  m_recordPath->setText(QDir::home().filePath(QStringLiteral("rotortwin-live.csv")));
  m_learning = new QDoubleSpinBox(recordRow);
  m_learning->setObjectName(QStringLiteral("liveLearning"));
  m_learning->setRange(0.5, 3600.0);
  m_learning->setDecimals(1);
  m_learning->setValue(60.0);
  rr->addWidget(m_record);
  rr->addWidget(m_recordPath, 1);
  rr->addWidget(m_learning);

  for (int i = 0; i < 3; ++i)
    m_labels[i] = new QLabel(this);
  form->addRow(m_labels[0], m_sourceKind);
  form->addRow(m_labels[1], m_sourceStack);
  form->addRow(m_labels[2], recordRow);
  root->addLayout(form);

  auto* buttons = new QHBoxLayout;
  m_start = new QPushButton(this);
  m_start->setObjectName(QStringLiteral("liveStart"));
  m_pause = new QPushButton(this);
  m_pause->setObjectName(QStringLiteral("livePause"));
  m_pause->setCheckable(true);
  m_stop = new QPushButton(this);
  m_stop->setObjectName(QStringLiteral("liveStop"));
  m_status = new QLabel(this);
  m_status->setObjectName(QStringLiteral("liveStatus"));
  // A changing status must not lay the window out again at every draw.
  m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  buttons->addWidget(m_start);
  buttons->addWidget(m_pause);
  buttons->addWidget(m_stop);
  buttons->addWidget(m_status, 1);
  root->addLayout(buttons);
  connect(m_start, &QPushButton::clicked, this, &LivePanel::start);
  connect(m_pause, &QPushButton::clicked, this, &LivePanel::togglePause);
  connect(m_stop, &QPushButton::clicked, this, &LivePanel::stop);

  auto* split = new QSplitter(Qt::Horizontal, this);
  m_tabs = new QTabWidget(split);
  m_tabs->setObjectName(QStringLiteral("liveTabs"));
  m_traces = new views::TimeTraceView(m_tabs);
  m_orbits = new views::OrbitView(m_tabs);
  m_spectrum = new views::SpectrumView(m_tabs);
  m_waterfall = new views::WaterfallView(m_tabs);
  m_bode = new views::BodeView(m_tabs);
  m_residuals = new views::StripChartView(m_tabs);
  m_shaftPage = new QWidget(m_tabs);
  m_shaftPage->setLayout(new QVBoxLayout);
  m_shaftPage->layout()->setContentsMargins(0, 0, 0, 0);
  m_shaft = new views::ThreadedShaftView(m_shaftPage);
  m_shaft->setObjectName(QStringLiteral("liveShaft"));
  // The deflection turns only while a session runs.
  m_shaft->setAnimated(false);
  m_shaftPage->layout()->addWidget(m_shaft);
  m_findings = new QListWidget(m_tabs);
  m_findings->setObjectName(QStringLiteral("liveFindings"));
  // A finding's evidence is a sentence or two: wrapped, not cut at the window's edge.
  m_findings->setWordWrap(true);
  for (QWidget* w : std::initializer_list<QWidget*>{ m_traces,
                                                     m_orbits,
                                                     m_spectrum,
                                                     m_waterfall,
                                                     m_bode,
                                                     m_residuals,
                                                     m_shaftPage,
                                                     m_findings })
    m_tabs->addTab(w, QString());
  m_tabStale.assign(TabCount, true);
  connect(m_tabs, &QTabWidget::currentChanged, this, [this](int) { drawCurrent(false); });

  auto* side = new QWidget(split);
  auto* sideLayout = new QVBoxLayout(side);
  sideLayout->setContentsMargins(0, 0, 0, 0);
  m_labels[3] = new QLabel(side);
  m_unbalance = new QLabel(side);
  m_unbalance->setObjectName(QStringLiteral("liveUnbalance"));
  m_unbalance->setWordWrap(true);
  m_unbalance->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  m_unbalance->setFixedHeight(m_unbalance->fontMetrics().lineSpacing() * 7);
  m_unbalance->setTextInteractionFlags(Qt::TextSelectableByMouse);
  m_labels[4] = new QLabel(side);
  m_events = new QListWidget(side);
  m_events->setObjectName(QStringLiteral("liveEvents"));
  m_events->setWordWrap(true);
  sideLayout->addWidget(m_labels[3]);
  sideLayout->addWidget(m_unbalance);
  sideLayout->addWidget(m_labels[4]);
  sideLayout->addWidget(m_events, 1);
  split->addWidget(m_tabs);
  split->addWidget(side);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 1);
  root->addWidget(split, 1);
}

void LivePanel::retranslate()
{
  m_sourceKind->setItemText(ReplaySource, tr("Replay of a log"));
  m_sourceKind->setItemText(MqttSource, tr("MQTT stream"));
  m_sourceKind->setItemText(SoundCard, tr("Sound card input"));
  m_labels[0]->setText(tr("Source:"));
  m_labels[1]->setText(tr("From:"));
  m_labels[2]->setText(tr("Record:"));
  m_labels[3]->setText(tr("Estimated unbalance"));
  m_labels[4]->setText(tr("Events"));
  m_replayBrowse->setText(tr("Browse..."));
  m_replaySpeed->setSuffix(tr(" x real time"));
  m_replayPath->setToolTip(tr("Any log RotorTwin reads (CSV, MAT, LVM, UFF, WAV)"));
  m_mqttUrl->setToolTip(
    tr("mqtt://HOST:PORT/TOPIC; blocks as described in docs/live-streaming.md"));
  m_sensitivity->setSuffix(tr(" mm per full scale"));
  m_sensitivity->setToolTip(
    tr("Channel 1 is the keyphasor; channels 2 and up are probes of this sensitivity"));
  m_record->setText(tr("to file"));
  m_learning->setPrefix(tr("learn healthy run for "));
  m_learning->setSuffix(tr(" s"));
  m_start->setText(tr("Start"));
  m_pause->setText(tr("Pause"));
  m_pause->setToolTip(tr("Holds the display; the session goes on and is still recorded"));
  m_stop->setText(tr("Stop"));
  const QStringList tabs = { tr("Time traces"), tr("Orbits"),    tr("Spectrum"), tr("Waterfall"),
                             tr("Bode"),        tr("Residuals"), tr("3D shaft"), tr("Findings") };
  for (int i = 0; i < m_tabs->count(); ++i)
    m_tabs->setTabText(i, tabs.value(i));
  if (!isRunning() && m_status->text().isEmpty())
    m_status->setText(tr("Not running"));
  refreshSoundInputs();
}

void LivePanel::changeEvent(QEvent* event)
{
  if (event->type() == QEvent::LanguageChange)
    retranslate();
  QWidget::changeEvent(event);
}

void LivePanel::refreshSoundInputs()
{
  if (!m_soundDevice)
    return;
  const QString current = m_soundDevice->currentText();
  m_soundDevice->clear();
  const auto devices = SoundCardSource::inputDevices();
  for (const auto& d : devices)
    m_soundDevice->addItem(d.description(), QVariant::fromValue(d));
  m_soundDevice->setEnabled(!devices.isEmpty());
  if (devices.isEmpty())
    m_soundNote->setText(tr("No sound input device was found on this computer."));
  else
    m_soundNote->setText(tr("%n sound input(s) found.", nullptr, static_cast<int>(devices.size())));
  const int i = m_soundDevice->findText(current);
  if (i >= 0)
    m_soundDevice->setCurrentIndex(i);
}

int LivePanel::soundInputCount() const
{
  return m_soundDevice->count();
}

bool LivePanel::isRunning() const
{
  return m_worker && !m_worker->isFinished();
}

QStringList LivePanel::messages() const
{
  QStringList out;
  for (int i = 0; i < m_events->count(); ++i)
    out << m_events->item(i)->text();
  return out;
}

QStringList LivePanel::findings() const
{
  QStringList out;
  for (int i = 0; i < m_findings->count(); ++i)
    out << m_findings->item(i)->text();
  return out;
}

QString LivePanel::statusText() const
{
  return m_status->text();
}

void LivePanel::updateButtons()
{
  const bool running = isRunning();
  m_start->setEnabled(!running &&
                      (m_sourceKind->currentIndex() != SoundCard || m_soundDevice->count() > 0));
  m_pause->setEnabled(running);
  m_stop->setEnabled(running);
  m_sourceKind->setEnabled(!running);
  m_sourceStack->setEnabled(!running);
  m_record->setEnabled(!running);
  m_recordPath->setEnabled(!running);
  m_learning->setEnabled(!running);
}

void LivePanel::start()
{
  if (isRunning())
    return;
  m_worker.reset();
  LiveSessionSettings settings;
  settings.learningS = m_learning->value();
  if (m_record->isChecked())
  {
    const QString path = m_recordPath->text().trimmed();
    if (path.isEmpty())
    {
      m_status->setText(tr("Name the file to record to, or untick Record."));
      return;
    }
    settings.recordPath = QDir::cleanPath(path).toStdString();
  }
  LiveSessionWorker::SourceFactory factory;
  switch (m_sourceKind->currentIndex())
  {
    case ReplaySource:
    {
      const QString path = m_replayPath->text().trimmed();
      if (path.isEmpty())
      {
        m_status->setText(tr("Name the log to replay."));
        return;
      }
      factory = LiveSessionWorker::replayFactory(path, m_replaySpeed->value());
      break;
    }
    case MqttSource:
    {
      io::MqttAddress address;
      try
      {
        address = io::parseMqttAddress(m_mqttUrl->text().trimmed().toStdString());
      }
      catch (const std::exception& e)
      {
        m_status->setText(QString::fromUtf8(e.what()));
        return;
      }
      factory = [address]() -> std::unique_ptr<io::SampleSource>
      { return std::make_unique<io::MqttSource>(address); };
      break;
    }
    case SoundCard:
    {
      if (m_soundDevice->count() == 0)
      {
        m_status->setText(tr("No sound input device was found on this computer."));
        return;
      }
      std::shared_ptr<SoundCardSource> made;
      try
      {
        made = std::make_shared<SoundCardSource>(m_soundDevice->currentData().value<QAudioDevice>(),
                                                 m_sensitivity->value() * 1e-3);
      }
      catch (const std::exception& e)
      {
        m_status->setText(QString::fromUtf8(e.what()));
        return;
      }
      // The factory hands the source made here to the worker (once).
      factory = [made]() mutable -> std::unique_ptr<io::SampleSource>
      {
        struct Forward : io::SampleSource
        {
          std::shared_ptr<SoundCardSource> s;
          io::SourceStatus next(io::SampleBlock& b, std::chrono::milliseconds t) override
          {
            return s->next(b, t);
          }
          void stop() override { s->stop(); }
          std::string description() const override { return s->description(); }
          std::vector<std::string> takeNotices() override { return s->takeNotices(); }
        };
        auto f = std::make_unique<Forward>();
        f->s = made;
        return f;
      };
      break;
    }
  }
  m_events->clear();
  m_findings->clear();
  m_latenciesMs.clear();
  m_shown = {};
  m_tabStale.assign(TabCount, true);
  m_paused = false;
  m_pause->setChecked(false);
  m_worker = std::make_unique<LiveSessionWorker>(m_document->rotor(), factory, settings);
  m_worker->start();
  m_status->setText(tr("Starting..."));
  m_timer->start();
  m_shaft->setAnimated(true);
  updateButtons();
  Q_EMIT runningChanged(true);
}

void LivePanel::togglePause()
{
  if (!isRunning())
    return;
  m_paused = !m_paused;
  m_pause->setChecked(m_paused);
  if (!m_paused)
    onTimer();
}

void LivePanel::stop()
{
  if (m_worker)
    m_worker->stop();
}

void LivePanel::onTimer()
{
  if (!m_worker)
    return;
  const bool finished = m_worker->isFinished();
  if (m_paused && !finished)
    return;
  LiveSnapshot next;
  const auto began = std::chrono::steady_clock::now();
  auto lap = [last = began](const char* what) mutable
  {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last).count();
    if (ms > 30.0 && qEnvironmentVariableIsSet("ROTORTWIN_LIVE_TIMING"))
      qInfo("live panel: %s took %.1f ms", what, ms);
    last = now;
  };
  if (m_worker->takeSnapshot(next, m_shown.version))
  {
    lap("taking the snapshot");
    const bool newData = next.newestBlockTaken != m_shown.newestBlockTaken &&
                         next.newestBlockTaken != std::chrono::steady_clock::time_point{};
    for (const auto& m : next.newMessages)
    {
      m_events->addItem(m);
      if (m_events->count() > 2000)
        delete m_events->takeItem(0);
    }
    if (!next.newMessages.isEmpty())
      m_events->scrollToBottom();
    for (const auto& f : next.newFindings)
      m_findings->addItem(f);
    lap("adding events");
    next.newMessages.clear();
    next.newFindings.clear();
    m_shown = std::move(next);
    m_tabStale.assign(TabCount, true);
    m_status->setText(m_shown.status);
    m_status->setToolTip(m_shown.status);
    m_unbalance->setText(m_shown.unbalance.isEmpty() ? tr("(not estimated yet)")
                                                     : m_shown.unbalance.join('\n'));
    lap("labels");
    // The 3D view's first frame is rendered (on its own thread) as soon as the shaft is known,
    // whether or not its tab is shown: VTK's first render compiles its shaders.
    if (m_shown.hasShaft && !m_shaftGeometrySet)
    {
      m_shaft->setShaft(m_shown.shaftGeometry);
      m_shaft->setMotion(m_shown.shaftMotion);
      m_shaftGeometrySet = true;
    }
    drawCurrent(newData);
    lap("drawing");
    m_longestDrawMs = std::max(
      m_longestDrawMs,
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count());
  }
  if (finished && !m_worker->takeSnapshot(next, m_shown.version))
  {
    m_timer->stop();
    // The last deflection stays drawn, still: no frames are rendered while nothing arrives.
    m_shaft->setAnimated(false);
    m_status->setText(tr("Stopped: %1").arg(m_shown.status));
    updateButtons();
    Q_EMIT runningChanged(false);
  }
}

void LivePanel::drawCurrent(bool measureLatency)
{
  const int tab = m_tabs->currentIndex();
  if (tab < 0 || tab >= TabCount || !m_tabStale[static_cast<std::size_t>(tab)])
    return;
  m_tabStale[static_cast<std::size_t>(tab)] = false;
  QWidget* drawn = m_tabs->currentWidget();
  const auto began = std::chrono::steady_clock::now();
  switch (tab)
  {
    case TabTraces:
      m_traces->setData(m_shown.traces);
      break;
    case TabOrbits:
      m_orbits->setData(m_shown.orbits);
      break;
    case TabSpectrum:
      m_spectrum->setData(m_shown.spectrum);
      break;
    case TabWaterfall:
    {
      m_waterfall->setDataSets(m_shown.waterfalls);
      break;
    }
    case TabBode:
      m_bode->setData(m_shown.bode);
      break;
    case TabResiduals:
      m_residuals->setData(m_shown.residuals);
      break;
    case TabShaft:
      if (m_shaft && m_shown.hasShaft)
      {
        if (!m_shaftGeometrySet)
        {
          m_shaft->setShaft(m_shown.shaftGeometry);
          m_shaftGeometrySet = true;
        }
        m_shaft->setMotion(m_shown.shaftMotion);
        drawn = m_shaft;
      }
      break;
    default:
      break;
  }
  auto& longest = m_tabDrawMs[static_cast<std::size_t>(tab)];
  longest = std::max(
    longest,
    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count());
  // The latency is measured on the chart views (a synchronous repaint); the 3D view renders
  // with OpenGL on its own schedule.
  if (measureLatency && drawn && drawn->isVisible() && tab != TabShaft && tab != TabFindings)
  {
    drawn->repaint();
    if (qEnvironmentVariableIsSet("ROTORTWIN_LIVE_TIMING"))
      qInfo("live panel: repaint of tab %d took %.1f ms",
            tab,
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began)
              .count());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() -
                                                                m_shown.newestBlockTaken)
                        .count();
    m_latenciesMs.push_back(ms);
  }
}

} // namespace rotortwin::workbench
