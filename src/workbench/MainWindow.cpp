#include "workbench/MainWindow.h"

#include "core/Conventions.h"
#include "twin/RunDocument.h"

#include "model/Mesh.h"
#include "model/ModelFile.h"
#include "signal/Spectrum.h"
#include "views/BodeView.h"
#include "views/CampbellView.h"
#include "views/ModeShapeView.h"
#include "views/OrbitView.h"
#include "views/PolarView.h"
#include "views/ShaftScene.h"
#include "views/ShaftView.h"
#include "views/SpectrumView.h"
#include "views/TimeTraceView.h"
#include "views/WaterfallView.h"
#include "workbench/AnalysisReactions.h"
#include "workbench/AppSettings.h"
#include "workbench/AttachedMeasurements.h"
#include "workbench/BalancingPanel.h"
#include "workbench/ComparePanel.h"
#include "workbench/CriticalSpeedTable.h"
#include "workbench/EditReactions.h"
#include "workbench/ExportReactions.h"
#include "workbench/FaultsPanel.h"
#include "workbench/FileSpectra.h"
#include "workbench/ImportPanel.h"
#include "workbench/JobRunner.h"
#include "workbench/LiveTuner.h"
#include "workbench/LogLoader.h"
#include "workbench/LogReadJob.h"
#include "workbench/MenuReactions.h"
#include "workbench/ModalPanel.h"
#include "workbench/ModelEditorPanel.h"
#include "workbench/ModelViewData.h"
#include "workbench/ProbeStations.h"
#include "workbench/ProjectFileReactions.h"
#include "workbench/RecoveryFiles.h"
#include "workbench/ReportWriter.h"
#include "workbench/SimulationPanel.h"
#include "workbench/StartupTrace.h"
#include "workbench/ViewReactions.h"
#include "workbench/ViewUpdateQueue.h"
#include "workbench/WorkerPool.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QJsonArray>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QProgressBar>
#include <QProgressDialog>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QStyle>
#include <QStyleOptionTab>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QToolBar>
#include <QUndoView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

namespace rotortwin::workbench
{
namespace
{
/// Version of the saved dock layout; layouts from before the proportional docks are dropped.
constexpr int kStateVersion = 2;

qint64 nowNs()
{
  static QElapsedTimer clock = []
  {
    QElapsedTimer t;
    t.start();
    return t;
  }();
  return clock.nsecsElapsed();
}
/// What the views show of a log: its summary (keyphasor, 1x vectors), traces and spectra in the
/// display unit, run-up maps and the orbits at the model's probe stations. Pure computation on
/// an immutable log: runs on a worker thread.
MeasuredViews computeMeasuredViews(const LoadedLog& logRef,
                                   const model::Rotor& rotor,
                                   const DisplayUnit& unit)
{
  MeasuredViews out;
  out.trace.quantity = MainWindow::tr("Signal");
  const LoadedLog* log = &logRef;
  out.summary = summariseMeasurement(*log);
  const QString simulatedTag =
    log->reference.simulated ? MainWindow::tr(" (simulated)") : QString();
  const io::Channel* keyphasor =
    log->log->keyphasorChannel ? &log->log->channels[*log->log->keyphasorChannel] : nullptr;
  const signal::SpeedProfile profile =
    out.summary.hasKeyphasor ? signal::speedProfile(out.summary.pulses) : signal::SpeedProfile{};
  // Length channels are shown in the display unit, like the model's.
  auto factorOf = [&unit](const std::string& u)
  {
    const double toM = metresPerUnit(u);
    return toM > 0 ? toM * unit.perMetre : 1.0;
  };
  auto unitOf = [&unit](const std::string& u)
  { return metresPerUnit(u) > 0 ? unit.symbol : QString::fromStdString(u); };
  for (const auto& c : log->log->channels)
  {
    const double f = factorOf(c.unit);
    views::TraceChannel tc;
    tc.name = QString::fromStdString(c.name) + simulatedTag;
    tc.unit = unitOf(c.unit);
    tc.sampleRateHz = c.sampleRateHz;
    tc.startOffsetS = c.startOffsetS;
    tc.samples = c.samples;
    for (double& v : tc.samples)
      v *= f;
    out.trace.channels.push_back(std::move(tc));
    if (keyphasor && keyphasor->name == c.name)
      continue;
    try
    {
      signal::SpectrumOptions opt;
      opt.averages = c.samples.size() > 8192 ? 8 : 1;
      const auto s = signal::amplitudeSpectrum(c.samples, c.sampleRateHz, opt, c.unit);
      views::SpectrumCurve curve;
      curve.name = QString::fromStdString(c.name) + simulatedTag;
      curve.frequencyHz = s.frequencyHz;
      curve.amplitude = s.values;
      for (double& v : curve.amplitude)
        v *= f;
      out.spectrum.unit = unitOf(c.unit);
      out.spectrum.curves.push_back(std::move(curve));
      if (out.maps.size() < 8)
      {
        std::vector<double> scaled = c.samples;
        for (double& v : scaled)
          v *= f;
        out.maps.push_back(runUpMap(
          scaled,
          c.sampleRateHz,
          out.summary.hasKeyphasor ? &profile : nullptr,
          MainWindow::tr("%1 measured%2").arg(QString::fromStdString(c.name), simulatedTag),
          unitOf(c.unit)));
      }
    }
    catch (const std::exception& e)
    {
      qWarning("%s: %s", c.name.c_str(), e.what());
    }
  }
  // A log of spectra (an analyser's export, FRFs): the Spectrum view shows the file's own
  // spectra, and the Time traces view says that there is no time series.
  if (log->log->channels.empty() && !log->log->spectra.empty())
  {
    QStringList omitted;
    out.spectrum = fileSpectra(*log->log, simulatedTag, &omitted);
    out.trace.emptyNote = noTimeSeriesNote(*log->log);
    if (!omitted.isEmpty())
      qWarning("Spectrum view: %s not shown (another unit or kind than the first spectrum)",
               qPrintable(omitted.join(QStringLiteral(", "))));
  }
  if (out.summary.hasKeyphasor)
  {
    out.spectrum.runningSpeedHz = out.summary.speedRpm / 60.0;
    out.spectrum.harmonicCount = 4;
  }
  // Measured orbits at each probe station of the model whose two probes are in the log.
  for (const ProbeStation& st : probeStations(rotor))
  {
    const io::Channel* a = log->log->find(st.first);
    const io::Channel* b = log->log->find(st.second);
    if (!a || !b || a->samples.size() != b->samples.size() || a->sampleRateHz != b->sampleRateHz ||
        metresPerUnit(a->unit) <= 0 || metresPerUnit(b->unit) <= 0)
      continue;
    std::vector<double> x = a->samples, y = b->samples;
    for (double& v : x)
      v *= factorOf(a->unit);
    for (double& v : y)
      v *= factorOf(b->unit);
    // Keyphasor dots only when the pulses share the probes' sample clock.
    const bool sameClock =
      out.summary.hasKeyphasor && keyphasor && keyphasor->sampleRateHz == a->sampleRateHz &&
      std::abs(keyphasor->startOffsetS - a->startOffsetS) < 0.5 / a->sampleRateHz;
    try
    {
      for (auto& c : stationOrbits(st,
                                   x,
                                   y,
                                   a->sampleRateHz,
                                   sameClock ? &out.summary.pulses : nullptr,
                                   MainWindow::tr("%1/%2 measured%3")
                                     .arg(QString::fromStdString(st.first),
                                          QString::fromStdString(st.second),
                                          simulatedTag),
                                   views::CurveOrigin::Measured))
        out.orbits.push_back(std::move(c));
    }
    catch (const std::exception& e)
    {
      qWarning("orbit at %s: %s", qPrintable(st.label()), e.what());
    }
  }
  return out;
}

/// What the model-side views are made of now: the live result, the model's measurements, the
/// active log's summary and orbits, the runs checked in the Simulation panel, the display unit.
ModelViewData::Sources modelViewSources(const ProjectDocument& document,
                                        const SteadyStateResult& live,
                                        const AttachedMeasurementData& attached,
                                        const MeasurementSummary& measured,
                                        const std::vector<views::OrbitCurve>& measuredOrbits,
                                        const SimulationPanel& simulation)
{
  ModelViewData::Sources in;
  in.rotor = &document.rotor();
  in.live = &live;
  in.attached = &attached;
  in.measured = &measured;
  in.measuredOrbits = &measuredOrbits;
  in.runs = &document.project().runs;
  in.checkedRuns = simulation.checkedRuns();
  in.unit = AppSettings::displacementDisplayUnit();
  return in;
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
  : QMainWindow(parent)
  , m_document(new ProjectDocument(this))
  , m_tuner(new LiveTuner(this))
{
  setObjectName(QStringLiteral("MainWindow"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/rotortwin.svg")));
  setAcceptDrops(true);
  setDockNestingEnabled(true);
  m_settings = new SettingsReaction(this, m_document, &m_translator);
  traceStartup("window: settings and translator");
  createViews();
  traceStartup("window: views");
  createDocks();
  traceStartup("window: panels");
  createActions();
  traceStartup("window: actions");

  m_unitsLabel = new QLabel(this);
  m_modelLabel = new QLabel(this);
  m_liveLabel = new QLabel(this);
  // Long texts must not set the window's minimum width (1280 px screens): clipped, with the
  // full text in the tooltip.
  for (QLabel* l : { m_modelLabel, m_liveLabel, m_unitsLabel })
    l->setMinimumWidth(60);
  statusBar()->addWidget(m_modelLabel, 1);
  statusBar()->addPermanentWidget(m_liveLabel);
  statusBar()->addPermanentWidget(m_unitsLabel);

  connect(m_document, &ProjectDocument::rotorChanged, this, &MainWindow::requestLive);
  connect(m_document, &ProjectDocument::modifiedChanged, this, &MainWindow::updateTitle);
  connect(m_document, &ProjectDocument::filePathChanged, this, &MainWindow::updateTitle);
  connect(m_document,
          &ProjectDocument::logsChanged,
          this,
          [this]
          {
            const QSignalBlocker block(m_logCombo);
            m_logCombo->clear();
            for (const auto& l : m_document->logs())
              m_logCombo->addItem(l.reference.name);
            if (!m_document->logs().empty())
            {
              if (!m_document->findLog(m_activeLog))
                m_activeLog = m_document->logs().back().reference.name;
              m_logCombo->setCurrentText(m_activeLog);
            }
            else
              m_activeLog.clear();
            refreshMeasuredViews();
            requestLive();
          });
  connect(m_tuner, &LiveTuner::resultReady, this, &MainWindow::showLive);
  m_attached = new AttachedMeasurementLoader(this);
  connect(
    m_attached, &AttachedMeasurementLoader::loaded, this, &MainWindow::showAttachedMeasurements);
  connect(m_simulation,
          &SimulationPanel::checkedRunsChanged,
          this,
          [this]
          {
            refreshSignalViews();
            refreshModelViews();
          });
  connect(
    m_import, &ImportPanel::imported, this, [this](const QString& name) { setActiveLog(name); });
  connect(m_simulation, &SimulationPanel::runFinished, this, &MainWindow::showRun);

  QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  if (!restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), kStateVersion))
  {
    resize(1500, 950);
    m_fitDocksOnShow = true;
  }
  else
    m_userArrangedDocks = true;
  retranslate();
  updateTitle();
}

MainWindow::~MainWindow()
{
  m_tuner->waitIdle();
}

void MainWindow::createViews()
{
  m_tabs = new QTabWidget(this);
  m_tabs->setObjectName(QStringLiteral("viewTabs"));
  m_tabs->setDocumentMode(true);
  m_time = new views::TimeTraceView(m_tabs);
  m_orbit = new views::OrbitView(m_tabs);
  m_spectrum = new views::SpectrumView(m_tabs);
  m_bode = new views::BodeView(m_tabs);
  m_polar = new views::PolarView(m_tabs);
  m_campbell = new views::CampbellView(m_tabs);
  m_waterfall = new views::WaterfallView(m_tabs);
  m_modeShape = new views::ModeShapeView(m_tabs);
  // The 3D view is made when its tab is first shown: an OpenGL widget anywhere in the window
  // turns on OpenGL composition of the whole window, which with a software renderer (Xvfb, VMs)
  // costs seconds before the first paint and a texture upload at every repaint of any widget.
  m_shaftPage = new QWidget(m_tabs);
  auto* shaftLayout = new QVBoxLayout(m_shaftPage);
  shaftLayout->setContentsMargins(0, 0, 0, 0);
  // The Campbell tab: the diagram over the table of its critical speeds (the chart's labels
  // pile up where modes cross the lines close together; the table gives every number).
  auto* campbellTab = new QSplitter(Qt::Vertical, m_tabs);
  m_campbellPage = campbellTab;
  campbellTab->setObjectName(QStringLiteral("campbellTab"));
  campbellTab->addWidget(m_campbell);
  m_criticalSpeeds = new CriticalSpeedTable(campbellTab);
  m_criticalSpeeds->setMinimumHeight(110);
  campbellTab->addWidget(m_criticalSpeeds);
  campbellTab->setStretchFactor(0, 2);
  campbellTab->setStretchFactor(1, 1);
  campbellTab->setChildrenCollapsible(false);
  for (QWidget* w : std::initializer_list<QWidget*>{ m_time,
                                                     m_orbit,
                                                     m_spectrum,
                                                     m_bode,
                                                     m_polar,
                                                     campbellTab,
                                                     m_waterfall,
                                                     m_modeShape,
                                                     m_shaftPage })
    m_tabs->addTab(w, QString());
  setCentralWidget(m_tabs);
  m_viewUpdates = new ViewUpdateQueue(m_tabs, this);
  connect(m_tabs,
          &QTabWidget::currentChanged,
          this,
          [this](int index)
          {
            if (m_tabs->widget(index) == m_shaftPage)
              ensureShaftView();
            // Saved and autosaved with the project: a recovery opens the tab the user was on.
            m_document->setViewState(QStringLiteral("view_tab"), index);
          });
}

void MainWindow::createDocks()
{
  m_import = new ImportPanel(m_document, this);
  m_modal = new ModalPanel(m_document, this);
  m_editor = new ModelEditorPanel(m_document, this);
  m_simulation = new SimulationPanel(m_document, this);
  m_compare = new ComparePanel(this);
  m_faults = new FaultsPanel(m_document, this);
  m_undoView = new QUndoView(m_document->undoStack(), this);
  m_undoView->setEmptyLabel(tr("<model as opened>"));

  auto dock = [this](QWidget* w, const QString& objectName, Qt::DockWidgetArea area)
  {
    auto* d = new QDockWidget(this);
    d->setObjectName(objectName);
    d->setWidget(w);
    addDockWidget(area, d);
    m_docks.append(d);
    return d;
  };
  auto* importDock = dock(m_import, QStringLiteral("dockImport"), Qt::LeftDockWidgetArea);
  auto* modalDock = dock(m_modal, QStringLiteral("dockModal"), Qt::LeftDockWidgetArea);
  auto* editorDock = dock(m_editor, QStringLiteral("dockModel"), Qt::LeftDockWidgetArea);
  auto* simDock = dock(m_simulation, QStringLiteral("dockSimulation"), Qt::RightDockWidgetArea);
  auto* compareDock = dock(m_compare, QStringLiteral("dockCompare"), Qt::RightDockWidgetArea);
  auto* undoDock = dock(m_undoView, QStringLiteral("dockUndo"), Qt::RightDockWidgetArea);
  // Fault studies need the width of the window (tables of probes x cases, the residual map):
  // below the views, hidden until asked for (Analysis > Fault studies, Ctrl+Shift+F).
  // In a scroll area: its pages are taller than what is left below the views at 1600 x 1000.
  auto* faultsScroll = new QScrollArea(this);
  faultsScroll->setWidget(m_faults);
  faultsScroll->setWidgetResizable(true);
  faultsScroll->setFrameShape(QFrame::NoFrame);
  m_faultsDock = dock(faultsScroll, QStringLiteral("dockFaults"), Qt::BottomDockWidgetArea);
  m_faultsDock->hide();
  // Balancing: hidden until asked for (Analysis > Balancing, Ctrl+Shift+B), a window of its own.
  m_balancing = new BalancingPanel(m_document, this);
  auto* balancingScroll = new QScrollArea(this);
  balancingScroll->setWidget(m_balancing);
  balancingScroll->setWidgetResizable(true);
  balancingScroll->setFrameShape(QFrame::NoFrame);
  m_balancingDock =
    dock(balancingScroll, QStringLiteral("dockBalancing"), Qt::BottomDockWidgetArea);
  m_balancingDock->hide();
  tabifyDockWidget(importDock, modalDock);
  tabifyDockWidget(modalDock, editorDock);
  // Simulation, comparison and history share the right column as tabs: stacked, neither reads
  // well at 1280 x 800.
  tabifyDockWidget(simDock, compareDock);
  tabifyDockWidget(compareDock, undoDock);
  editorDock->raise();
  simDock->raise();
  // Dock tabs on top, where they read like the view tabs; panels keep a usable width.
  setTabPosition(Qt::AllDockWidgetAreas, QTabWidget::North);
  setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks | GroupedDragging);
  m_import->setMinimumWidth(300);
  m_modal->setMinimumWidth(300);
  m_editor->setMinimumWidth(300);
  m_simulation->setMinimumWidth(260);
  m_compare->setMinimumWidth(260);
  fitDocks();
}

void MainWindow::fitDocks()
{
  // Left panels (charts, tables) get 30 % of the width, the right ones 22 %, the views the
  // rest.
  QDockWidget *left = nullptr, *right = nullptr;
  for (auto* d : m_docks)
  {
    if (d->widget() == m_editor)
      left = d;
    else if (d->widget() == m_simulation)
      right = d;
  }
  if (!left || !right)
    return;
  const int w = std::max(width(), 1000);
  // The right column shows its dock tabs (Simulation, Compare, History) whole where 30 % of the
  // width allows it: the Norwegian titles need about 310 px, 22 % of 1280 px is 281.
  int rightWidth = w * 22 / 100;
  for (QTabBar* bar : findChildren<QTabBar*>(Qt::FindDirectChildrenOnly))
  {
    bool isRight = false;
    int tabsPx = 24; // the dock area's frame and the splitter handle
    QStyleOptionTab opt;
    opt.initFrom(bar);
    opt.shape = bar->shape();
    const int padding = bar->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, &opt, bar);
    for (int i = 0; i < bar->count(); ++i)
    {
      isRight = isRight || (bar->tabText(i) == right->windowTitle() && !bar->tabText(i).isEmpty());
      tabsPx += bar->fontMetrics().horizontalAdvance(bar->tabText(i)) + padding;
    }
    if (isRight)
      rightWidth = std::max(rightWidth, std::min(tabsPx, w * 30 / 100));
  }
  // What the right column takes beyond its 22 % comes from the left one: the views keep theirs.
  const int leftWidth = std::max(w * 30 / 100 - (rightWidth - w * 22 / 100), 300);
  resizeDocks({ left, right }, { leftWidth, rightWidth }, Qt::Horizontal);
}

void MainWindow::showEvent(QShowEvent* event)
{
  QMainWindow::showEvent(event);
  if (m_fitDocksOnShow)
  {
    m_fitDocksOnShow = false;
    // After the first layout pass: resizeDocks before it works from provisional sizes.
    QTimer::singleShot(0, this, &MainWindow::fitDocks);
  }
}

void MainWindow::afterFirstPaint(std::function<void()> job)
{
  if (m_painted)
  {
    QTimer::singleShot(0, this, std::move(job));
    return;
  }
  m_afterFirstPaint.push_back(std::move(job));
  if (m_afterFirstPaint.size() == 1)
  {
    m_tabs->tabBar()->installEventFilter(this);
    // No paint (minimised, an offscreen platform): run anyway.
    QTimer::singleShot(kFirstPaintWaitMs, this, &MainWindow::firstPaintDone);
  }
}

void MainWindow::firstPaintDone()
{
  if (m_painted)
    return;
  m_painted = true;
  m_tabs->tabBar()->removeEventFilter(this);
  // Queued: the jobs run after this paint has reached the screen.
  for (auto& job : m_afterFirstPaint)
    QTimer::singleShot(0, this, std::move(job));
  m_afterFirstPaint.clear();
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event)
{
  if (watched == m_tabs->tabBar() && event->type() == QEvent::Paint)
    firstPaintDone();
  return QMainWindow::eventFilter(watched, event);
}

void MainWindow::resizeEvent(QResizeEvent* event)
{
  QMainWindow::resizeEvent(event);
  // Until the user has arranged the docks, keep the proportions when the window is resized
  // (a first maximise, the test's 1600 x 1000 and 1280 x 800).
  if (!m_userArrangedDocks && isVisible())
    QTimer::singleShot(0, this, &MainWindow::fitDocks);
}

void MainWindow::createActions()
{
  m_fileMenu = menuBar()->addMenu(QString());
  m_editMenu = menuBar()->addMenu(QString());
  m_viewMenu = menuBar()->addMenu(QString());
  m_analysisMenu = menuBar()->addMenu(QString());
  m_helpMenu = menuBar()->addMenu(QString());
  // An action in a menu (its text comes from retranslate); what it does is owned by a reaction
  // class (ProjectFileReactions.h, EditReactions.h, ViewReactions.h, AnalysisReactions.h,
  // ExportReactions.h, MenuReactions.h).
  ToolbarActions toolbar = createFileMenu();
  const UndoRedoActions undoRedo = createEditMenu();
  toolbar.undo = undoRedo.undo;
  toolbar.redo = undoRedo.redo;
  for (auto* d : m_docks)
    m_viewMenu->addAction(d->toggleViewAction());
  m_viewMenu->addSeparator();
  addShowViewTabActions(m_viewMenu, m_tabs, this);
  toolbar.run = createAnalysisMenu();
  new AboutReaction(
    menuAction(m_helpMenu, QStringLiteral("actAbout"), {}, QKeySequence::HelpContents), this);
  createToolbar(toolbar);
}

QAction* MainWindow::menuAction(QMenu* menu,
                                const QString& objectName,
                                const QString& icon,
                                const QKeySequence& shortcut)
{
  auto* a = new QAction(this);
  a->setObjectName(objectName);
  if (!icon.isEmpty())
    a->setIcon(QIcon(icon));
  a->setShortcut(shortcut);
  menu->addAction(a);
  return a;
}

MainWindow::ToolbarActions MainWindow::createFileMenu()
{
  ToolbarActions toolbar;
  ProjectFileReactions::Actions files;
  files.openModel =
    menuAction(m_fileMenu, QStringLiteral("actNewFromModel"), {}, QKeySequence::New);
  files.open = menuAction(
    m_fileMenu, QStringLiteral("actOpen"), QStringLiteral(":/icons/open.svg"), QKeySequence::Open);
  m_recentMenu = m_fileMenu->addMenu(QString());
  m_recentMenu->setObjectName(QStringLiteral("menuRecent"));
  files.recentMenu = m_recentMenu;
  toolbar.import = menuAction(m_fileMenu,
                              QStringLiteral("actImport"),
                              QStringLiteral(":/icons/import.svg"),
                              QKeySequence(Qt::CTRL | Qt::Key_I));
  new ShowDockReaction(toolbar.import, dockOf(m_import), m_import->pathEdit());
  m_fileMenu->addSeparator();
  files.save = menuAction(
    m_fileMenu, QStringLiteral("actSave"), QStringLiteral(":/icons/save.svg"), QKeySequence::Save);
  files.saveAs = menuAction(m_fileMenu, QStringLiteral("actSaveAs"), {}, QKeySequence::SaveAs);
  m_files = new ProjectFileReactions(this, m_document, files, fileHooks());
  toolbar.open = files.open;
  toolbar.save = files.save;
  m_fileMenu->addSeparator();
  toolbar.report = menuAction(m_fileMenu,
                              QStringLiteral("actReport"),
                              QStringLiteral(":/icons/report.svg"),
                              QKeySequence(Qt::CTRL | Qt::Key_P));
  m_reportExport = new ReportExportReaction(toolbar.report, this, [this] { return reportInput(); });
  auto* exportAct = menuAction(
    m_fileMenu, QStringLiteral("actExportChart"), {}, QKeySequence(Qt::CTRL | Qt::Key_E));
  new ViewExportReaction(exportAct,
                         this,
                         { m_tabs,
                           ShaftTab,
                           [this](int tab) { return chartView(static_cast<ViewTab>(tab)); },
                           [this] { return ensureShaftView(); } });
  m_fileMenu->addSeparator();
  auto* quitAct = menuAction(m_fileMenu, QStringLiteral("actQuit"), {}, QKeySequence::Quit);
  connect(quitAct, &QAction::triggered, this, &QWidget::close);
  return toolbar;
}

UndoRedoActions MainWindow::createEditMenu()
{
  const UndoRedoActions undoRedo(m_document->undoStack(), this);
  m_editMenu->addAction(undoRedo.undo);
  m_editMenu->addAction(undoRedo.redo);
  m_editMenu->addSeparator();
  m_settings->setAction(menuAction(m_editMenu,
                                   QStringLiteral("actSettings"),
                                   QStringLiteral(":/icons/settings.svg"),
                                   QKeySequence::Preferences),
                        [this]
                        {
                          retranslate();
                          refreshMeasuredViews();
                        });
  return undoRedo;
}

QAction* MainWindow::createAnalysisMenu()
{
  auto* runAct = menuAction(m_analysisMenu,
                            QStringLiteral("actRun"),
                            QStringLiteral(":/icons/run.svg"),
                            QKeySequence(Qt::Key_F5));
  auto* cancelAct = menuAction(
    m_analysisMenu, QStringLiteral("actCancel"), QStringLiteral(":/icons/cancel.svg"), {});
  new AnalysisRunReaction(runAct, cancelAct, m_simulation);
  new FloatingDockReaction(menuAction(m_analysisMenu,
                                      QStringLiteral("actFaults"),
                                      {},
                                      QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F)),
                           this,
                           m_faultsDock,
                           QSize(1300, 760),
                           true);
  new FloatingDockReaction(menuAction(m_analysisMenu,
                                      QStringLiteral("actBalancing"),
                                      {},
                                      QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B)),
                           this,
                           m_balancingDock,
                           QSize(1250, 900),
                           false);
  new LiveWindowReaction(menuAction(m_analysisMenu,
                                    QStringLiteral("actLive"),
                                    {},
                                    QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L)),
                         this,
                         m_document);
  return runAct;
}

void MainWindow::createToolbar(const ToolbarActions& actions)
{
  auto* toolbar = addToolBar(QString());
  toolbar->setObjectName(QStringLiteral("mainToolbar"));
  m_logCombo = new QComboBox(this);
  m_logCombo->setObjectName(QStringLiteral("logCombo"));
  m_logCombo->setMinimumContentsLength(24);
  connect(m_logCombo, &QComboBox::currentTextChanged, this, &MainWindow::setActiveLog);
  toolbar->addAction(actions.open);
  toolbar->addAction(actions.save);
  toolbar->addAction(actions.import);
  toolbar->addSeparator();
  toolbar->addAction(actions.undo);
  toolbar->addAction(actions.redo);
  toolbar->addSeparator();
  toolbar->addAction(actions.run);
  toolbar->addAction(actions.report);
  toolbar->addSeparator();
  toolbar->addWidget(m_logCombo);
}

ProjectFileReactions::WindowHooks MainWindow::fileHooks()
{
  ProjectFileReactions::WindowHooks hooks;
  hooks.modelShown = [this](const model::Rotor& rotor, const QString& modelPath)
  {
    loadAttachedMeasurements(rotor, modelPath);
    updateTitle();
  };
  hooks.projectViewRestored = [this](const QJsonObject& view)
  {
    const QString active = view.value(QStringLiteral("active_log")).toString();
    if (!active.isEmpty())
      setActiveLog(active);
    m_tabs->setCurrentIndex(view.value(QStringLiteral("view_tab")).toInt(0));
  };
  hooks.logOpened = [this](const QString& path)
  {
    QDockWidget* dock = dockOf(m_import);
    dock->show();
    dock->raise();
    m_import->startPreview(path);
  };
  hooks.aboutToSave = [this]
  {
    m_document->setViewSetting(QStringLiteral("active_log"), m_activeLog);
    m_document->setViewSetting(QStringLiteral("view_tab"), m_tabs->currentIndex());
  };
  return hooks;
}

QDockWidget* MainWindow::dockOf(QWidget* panel) const
{
  for (auto* d : m_docks)
    if (d->widget() == panel)
      return d;
  return nullptr;
}

void MainWindow::retranslate()
{
  m_fileMenu->setTitle(tr("&File"));
  m_editMenu->setTitle(tr("&Edit"));
  m_viewMenu->setTitle(tr("&View"));
  m_analysisMenu->setTitle(tr("&Analysis"));
  m_helpMenu->setTitle(tr("&Help"));
  m_recentMenu->setTitle(tr("Open &recent"));
  const QStringList tabNames = { tr("Time traces"), tr("Orbits"),      tr("Spectrum"),
                                 tr("Bode"),        tr("Polar"),       tr("Campbell"),
                                 tr("Waterfall"),   tr("Mode shapes"), tr("3D shaft") };
  for (int i = 0; i < m_tabs->count(); ++i)
    m_tabs->setTabText(i, tabNames.value(i));
  const QStringList dockNames = { tr("Import"),  tr("Modal identification"),
                                  tr("Model"),   tr("Simulation"),
                                  tr("Compare"), tr("History"),
                                  tr("Faults"),  tr("Balancing") };
  for (int i = 0; i < m_docks.size(); ++i)
    m_docks[i]->setWindowTitle(dockNames.value(i));
  const QHash<QString, QString> texts = {
    { QStringLiteral("actNewFromModel"), tr("&Open model...") },
    { QStringLiteral("actOpen"), tr("&Open project or model...") },
    { QStringLiteral("actImport"), tr("&Import log...") },
    { QStringLiteral("actSave"), tr("&Save project") },
    { QStringLiteral("actSaveAs"), tr("Save project &as...") },
    { QStringLiteral("actReport"), tr("Export &report (HTML/PDF)...") },
    { QStringLiteral("actExportChart"), tr("&Export current view (PNG/SVG/CSV)...") },
    { QStringLiteral("actQuit"), tr("&Quit") },
    { QStringLiteral("actSettings"), tr("&Settings...") },
    { QStringLiteral("actRun"), tr("&Run analysis") },
    { QStringLiteral("actCancel"), tr("&Cancel analysis") },
    { QStringLiteral("actFaults"), tr("&Fault studies...") },
    { QStringLiteral("actBalancing"), tr("&Balancing...") },
    { QStringLiteral("actLive"), tr("&Live...") },
    { QStringLiteral("actAbout"), tr("&About RotorTwin") },
  };
  for (auto* a : findChildren<QAction*>())
    if (texts.contains(a->objectName()))
      a->setText(texts.value(a->objectName()));
  // The menu shows Escape beside Cancel (text after a tab is drawn as the shortcut).
  if (auto* a = findChild<QAction*>(QStringLiteral("actCancel")))
    a->setText(a->text() + QStringLiteral("\t") +
               QKeySequence(Qt::Key_Escape).toString(QKeySequence::NativeText));
  for (int i = 0; i < m_tabs->count(); ++i)
    if (auto* a = findChild<QAction*>(QStringLiteral("actView%1").arg(i)))
      a->setText(tr("Show %1").arg(tabNames.value(i)));
  const DisplayUnit u = AppSettings::displacementDisplayUnit();
  if (m_unitsLabel)
    m_unitsLabel->setText(
      tr("Units: displacement %1 pk, speed rpm, frequency Hz, stiffness N/m, damping N s/m")
        .arg(u.symbol));
  if (m_unitsLabel)
    m_unitsLabel->setToolTip(m_unitsLabel->text());
}

void MainWindow::changeEvent(QEvent* event)
{
  if (event->type() == QEvent::LanguageChange)
    retranslate();
  QMainWindow::changeEvent(event);
}

void MainWindow::updateTitle()
{
  const QString name = m_document->filePath().isEmpty()
                         ? QString::fromStdString(m_document->rotor().name)
                         : QFileInfo(m_document->filePath()).fileName();
  setWindowTitle(QStringLiteral("%1[*] - RotorTwin").arg(name.isEmpty() ? tr("untitled") : name));
  setWindowModified(m_document->isModified());
  if (m_modelLabel)
  {
    const auto& r = m_document->rotor();
    m_modelLabel->setText(tr("Model: %1, L = %2 m, %3 disks, %4 bearings, %5 probes")
                            .arg(QString::fromStdString(r.name))
                            .arg(r.shaftLengthM(), 0, 'f', 3)
                            .arg(r.disks.size())
                            .arg(r.bearings.size())
                            .arg(r.probes.size()));
    m_modelLabel->setToolTip(m_modelLabel->text());
  }
}

bool MainWindow::openFile(const QString& path, bool quiet)
{
  return m_files->openFile(path, quiet);
}

bool MainWindow::openModel(const QString& path, bool quiet)
{
  return m_files->openModel(path, quiet);
}

bool MainWindow::openProject(const QString& path, bool quiet)
{
  return m_files->openProject(path, quiet);
}

bool MainWindow::saveProject(const QString& path, bool quiet)
{
  return m_files->saveProject(path, quiet);
}

bool MainWindow::importLogDirect(const QString& path, bool quiet)
{
  // Read, guess the mapping and map on a worker; the window stays live meanwhile (a local
  // event loop waits here), with a progress bar and Cancel in the status bar. Each call has its
  // own job, so two imports run side by side and neither waits for the other.
  LogReference ref;
  ref.path = QFileInfo(path).absoluteFilePath();
  ref.name = QFileInfo(path).fileName();
  ref.simulated = ref.name.contains(QLatin1String("simulated"), Qt::CaseInsensitive);
  auto mapping = std::make_shared<QVector<ChannelMapping>>();
  LogReadJob job(LogErrorPlace::Elsewhere);
  auto* progressRow = new QWidget(statusBar());
  auto* rowLayout = new QHBoxLayout(progressRow);
  rowLayout->setContentsMargins(0, 0, 0, 0);
  rowLayout->addWidget(new QLabel(tr("Reading %1").arg(ref.name), progressRow));
  auto* bar = new QProgressBar(progressRow);
  bar->setRange(0, 1000);
  bar->setMaximumWidth(160);
  bar->setTextVisible(false);
  rowLayout->addWidget(bar);
  auto* cancel = new QPushButton(tr("Cancel"), progressRow);
  cancel->setObjectName(QStringLiteral("cancelLogRead"));
  rowLayout->addWidget(cancel);
  statusBar()->addPermanentWidget(progressRow);
  connect(&job, &LogReadJob::progress, bar, &QProgressBar::setValue);
  connect(cancel, &QPushButton::clicked, &job, &LogReadJob::cancel);
  LogReadOutcome outcome;
  connect(&job, &LogReadJob::finished, this, [&outcome](const LogReadOutcome& o) { outcome = o; });
  job.start(
    [path, ref, mapping, rotor = m_document->rotor()](const io::ReadOptions& streaming)
    {
      auto log = std::make_shared<io::RigLog>(readRawLog(path, 0.0, streaming));
      LogReference guessed = ref;
      guessed.channels = guessMapping(*log, rotor);
      channelMapFor(guessed).apply(*log);
      *mapping = guessed.channels;
      return std::shared_ptr<const io::RigLog>(std::move(log));
    });
  job.waitInEventLoop();
  delete progressRow;
  if (!outcome.log)
  {
    const QString text = outcome.cancelled
                           ? tr("Reading %1 was cancelled; nothing was imported.").arg(ref.name)
                           : outcome.error;
    if (outcome.cancelled)
      statusBar()->showMessage(text, 5000);
    else if (!quiet)
      QMessageBox::warning(this, tr("Cannot import log"), text);
    else
      qWarning("%s", qPrintable(text));
    return false;
  }
  ref.channels = *mapping;
  m_document->addLog(LoadedLog{ ref, outcome.log });
  setActiveLog(ref.name);
  return true;
}

namespace
{
/// A recovery set read back on a worker, with its logs read and mapped.
struct RecoveredSession
{
  RecoveryFiles::Recovered files;
  std::vector<LoadedLog> logs;
  QStringList logProblems;
};

RecoveredSession readRecoveredSession(const QString& setFolder, const JobContext& job)
{
  RecoveredSession out;
  // Runs' data first (half of the bar), then the logs.
  out.files = RecoveryFiles::read(setFolder,
                                  [&job](double f)
                                  {
                                    job.throwIfCancelled();
                                    job.setProgress(0.5 * f);
                                  });
  const auto& refs = out.files.project.logs;
  for (int i = 0; i < refs.size(); ++i)
  {
    job.throwIfCancelled();
    try
    {
      out.logs.push_back(loadLog(refs[i]));
    }
    catch (const std::exception& e)
    {
      out.logProblems << QString::fromStdString(e.what());
    }
    job.setProgress(0.5 + 0.5 * (i + 1) / refs.size());
  }
  return out;
}
} // namespace

bool MainWindow::offerRecovery(std::optional<bool> accept)
{
  // The newest set of an instance that died (another live instance's set is locked and never
  // offered), taken for this process while it is offered.
  const std::optional<RecoveryFiles::Offer> offer = RecoveryFiles::takeRecoverable();
  if (!offer)
    return false;
  bool yes = accept.value_or(false);
  if (!accept)
    yes = QMessageBox::question(this,
                                tr("Recover unsaved work?"),
                                tr("RotorTwin did not close normally. Recover the project as it "
                                   "was at the last autosave (%1)?")
                                  .arg(QLocale().toString(offer->written, QLocale::ShortFormat)),
                                QMessageBox::Yes | QMessageBox::No) == QMessageBox::Yes;
  if (!yes)
  {
    RecoveryFiles::discardSet(offer->folder);
    return false;
  }
  // Read on a worker while the window keeps painting; the progress dialog is modal so that
  // nothing else is opened meanwhile.
  const QString setFolder = offer->folder;
  auto outcome = runWithProgressDialog<RecoveredSession>(
    this,
    tr("Reading the autosaved project ..."),
    [setFolder](const JobContext& job) { return readRecoveredSession(setFolder, job); });
  if (!outcome.value)
  {
    // The set stays for the next start.
    RecoveryFiles::release(setFolder);
    if (outcome.cancelled)
      statusBar()->showMessage(tr("Recovery cancelled; it is offered again at the next start"),
                               10000);
    else
      QMessageBox::warning(this, tr("Recovery failed"), outcome.error);
    return false;
  }
  RecoveredSession& session = *outcome.value;
  // The set becomes this window's own: the next autosave reuses its run files.
  RecoveryFiles::adopt(setFolder);
  const QJsonObject view = session.files.project.viewSettings;
  m_document->resetToProject(std::move(session.files.project), session.files.originalPath);
  for (auto& log : session.logs)
    m_document->addLog(std::move(log));
  // The recovered state is unsaved work: it stays marked modified (and autosaved).
  m_document->markUnsaved();
  const QString active = view.value(QStringLiteral("active_log")).toString();
  if (!active.isEmpty())
    setActiveLog(active);
  if (view.contains(QStringLiteral("view_tab")))
    m_tabs->setCurrentIndex(view.value(QStringLiteral("view_tab")).toInt(0));
  if (!session.logProblems.isEmpty())
    statusBar()->showMessage(
      tr("Logs not found: %1").arg(session.logProblems.join(QStringLiteral("; "))), 15000);
  else
    statusBar()->showMessage(tr("Recovered the autosaved project"), 10000);
  updateTitle();
  return true;
}

void MainWindow::noteNotOpenedOverRecovery(const QStringList& files)
{
  statusBar()->showMessage(tr("Recovered the autosaved project; %1 was not opened over it")
                             .arg(files.join(QStringLiteral(", "))),
                           20000);
}

QString MainWindow::activeLogName() const
{
  return m_activeLog;
}

void MainWindow::setActiveLog(const QString& name)
{
  if (!m_document->findLog(name))
    return;
  m_activeLog = name;
  m_document->setViewState(QStringLiteral("active_log"), name);
  if (m_logCombo->currentText() != name)
    m_logCombo->setCurrentText(name);
  if (m_faults)
    m_faults->setActiveLog(name);
  refreshMeasuredViews();
  requestLive();
}

void MainWindow::flushViewUpdates(QWidget* view) const
{
  // Readers of a view (tests, export, report) get it as the data already asked for make it.
  const_cast<MainWindow*>(this)->settleMeasuredViews();
  m_viewUpdates->flush(view);
}

views::BodeView* MainWindow::bodeView() const
{
  flushViewUpdates(m_bode);
  return m_bode;
}

views::OrbitView* MainWindow::orbitView() const
{
  flushViewUpdates(m_orbit);
  return m_orbit;
}

views::CampbellView* MainWindow::campbellView() const
{
  flushViewUpdates(m_campbellPage);
  return m_campbell;
}

views::ShaftView* MainWindow::shaftView() const
{
  flushViewUpdates(m_shaftPage);
  return const_cast<MainWindow*>(this)->ensureShaftView();
}

views::ShaftView* MainWindow::ensureShaftView()
{
  if (!m_shaft)
  {
    m_shaft = new views::ShaftView(m_shaftPage);
    m_shaftPage->layout()->addWidget(m_shaft);
    applyShaftInput();
  }
  return m_shaft;
}

void MainWindow::applyShaftInput()
{
  if (!m_shaft || !m_pendingShaft)
    return;
  const ShaftInput input = std::move(*m_pendingShaft);
  m_pendingShaft.reset();
  const model::Rotor& rotor = input.rotor;
  const SteadyStateResult& live = input.live;
  try
  {
    const model::Mesh mesh = model::buildMesh(rotor);
    m_shaft->setShaft(views::ShaftGeometry::fromRotor(rotor, mesh));
    views::ShaftMotion motion;
    if (live.error.empty() && live.nodeX.size() == mesh.nodeCount())
    {
      motion.kind = views::ShaftMotion::Kind::Harmonic;
      motion.label = tr("1x operating deflection at %1 rpm").arg(live.operatingSpeedRpm, 0, 'f', 0);
      motion.frequencyHz = live.operatingSpeedRpm / 60.0;
      motion.x = live.nodeX;
      motion.y = live.nodeY;
    }
    m_shaft->setMotion(motion);
  }
  catch (const std::exception& e)
  {
    // A model the mesher refuses is reported by the model editor; the 3D view says it too.
    statusBar()->showMessage(tr("3D view: %1").arg(QString::fromStdString(e.what())), 10000);
  }
}

CriticalSpeedTable* MainWindow::criticalSpeedTable() const
{
  flushViewUpdates(m_campbellPage);
  return m_criticalSpeeds;
}

bool MainWindow::viewUpdatesPending() const
{
  return m_viewUpdates->isPending();
}

views::ChartViewBase* MainWindow::chartView(ViewTab tab) const
{
  if (tab == CampbellTab)
  {
    flushViewUpdates(m_campbellPage);
    return m_campbell; // the tab holds the diagram and its critical-speed table
  }
  flushViewUpdates(m_tabs->widget(tab));
  return qobject_cast<views::ChartViewBase*>(m_tabs->widget(tab));
}

void MainWindow::showRun(int runIndex)
{
  const auto& runs = m_document->project().runs;
  if (runIndex < 0 || runIndex >= runs.size())
    return;
  const RunRecord& run = runs[runIndex];
  // New runs are listed checked (SimulationPanel::refreshRuns), so the views already hold it;
  // the view of its kind comes to the front, and where a view shows one of several data sets,
  // it shows this run's.
  if (run.analysis == QLatin1String("unbalance"))
    m_tabs->setCurrentIndex(BodeTab);
  else if (run.analysis == QLatin1String("modes"))
    m_tabs->setCurrentIndex(ModeShapeTab);
  else if (run.analysis == QLatin1String("campbell") ||
           run.analysis == QLatin1String("critical-speeds"))
  {
    m_tabs->setCurrentIndex(CampbellTab);
    flushViewUpdates(m_campbellPage);
    m_criticalSpeeds->clearSelection();
    const QItemSelectionModel::SelectionFlags flags =
      QItemSelectionModel::Select | QItemSelectionModel::Rows;
    QTableWidgetItem* first = nullptr;
    for (int r = 0; r < m_criticalSpeeds->rowCount(); ++r)
      if (auto* item = m_criticalSpeeds->item(r, CriticalSpeedTable::ColSource);
          item && item->text() == run.name)
      {
        m_criticalSpeeds->selectionModel()->select(m_criticalSpeeds->model()->index(r, 0), flags);
        first = first ? first : item;
      }
    if (first)
      m_criticalSpeeds->scrollToItem(first, QAbstractItemView::PositionAtTop);
  }
  else if (run.analysis == QLatin1String("speed-control"))
  {
    m_tabs->setCurrentIndex(TimeTab);
    flushViewUpdates(m_waterfall); // the chooser must list this run's maps first
    const auto& maps = m_waterfall->dataSets();
    for (std::size_t i = 0; i < maps.size(); ++i)
      if (maps[i].name.endsWith(QLatin1Char(' ') + run.name))
      {
        m_waterfall->showDataSet(static_cast<int>(i));
        break;
      }
  }
}

void MainWindow::requestLive()
{
  if (m_document->rotor().sections.empty())
    return;
  SteadyStateRequest r;
  r.rotor = m_document->rotor();
  const auto params = m_simulation->parameters();
  r.speedsRpm = linearSpeeds(params.speedFromRpm, params.speedToRpm, 61);
  // A measured run-up is compared over its whole span, finely enough to resolve a resonance of
  // the rig's damping (half-power width 2 zeta N: 130 rpm at 1648 rpm and zeta 0.04).
  if (const auto extra = m_attachedData.comparisonSpeedsRpm(); !extra.empty())
  {
    r.speedsRpm.insert(r.speedsRpm.end(), extra.begin(), extra.end());
    std::sort(r.speedsRpm.begin(), r.speedsRpm.end());
    r.speedsRpm.erase(std::unique(r.speedsRpm.begin(), r.speedsRpm.end()), r.speedsRpm.end());
  }
  r.operatingSpeedRpm = m_measured.hasKeyphasor && m_measured.speedRpm > 0
                          ? m_measured.speedRpm
                          : m_attachedData.dwellSpeedRpm().value_or(params.operatingSpeedRpm);
  m_liveRequestedNs = nowNs();
  m_tuner->request(std::move(r));
}

void MainWindow::showLive(const SteadyStateResult& result)
{
  m_live = result;
  const double editToDataMs = static_cast<double>(nowNs() - m_liveRequestedNs) * 1e-6;
  if (!result.error.empty())
    m_liveLabel->setText(tr("Model: %1").arg(QString::fromStdString(result.error)));
  else
    m_liveLabel->setText(tr("Model response %1 ms").arg(result.computeMs, 0, 'f', 1));
  (void)editToDataMs;
  refreshModelViews();
  refreshCompare();
  Q_EMIT liveViewsUpdated();
}

void MainWindow::refreshMeasuredViews()
{
  // The log's spectra, maps and orbits are computed on a worker (a 48 kHz log takes seconds);
  // the views are refreshed when they arrive. A newer request makes an older result stale.
  const LoadedLog* log = m_document->findLog(m_activeLog);
  if (!log)
  {
    if (m_measuredWatcher)
      m_measuredWatcher->deleteLater();
    m_measuredWatcher = nullptr;
    MeasuredViews none;
    none.trace.emptyNote = tr("No log yet: File > Import log... (Ctrl+I), or drop a file here.");
    applyMeasuredViews(std::move(none));
    return;
  }
  auto* watcher = new QFutureWatcher<MeasuredViews>(this);
  connect(watcher,
          &QFutureWatcher<MeasuredViews>::finished,
          this,
          [this, watcher] { measuredViewsFinished(watcher); });
  if (m_measuredWatcher)
    m_measuredWatcher->deleteLater(); // stale: its result is never shown
  m_measuredWatcher = watcher;
  watcher->setFuture(QtConcurrent::run(
    workerPool(),
    [log = *log, rotor = m_document->rotor(), unit = AppSettings::displacementDisplayUnit()]
    { return computeMeasuredViews(log, rotor, unit); }));
}

void MainWindow::measuredViewsFinished(QFutureWatcher<MeasuredViews>* watcher)
{
  if (watcher != m_measuredWatcher)
    return; // stale, or already applied by settleMeasuredViews()
  m_measuredWatcher = nullptr;
  watcher->deleteLater();
  applyMeasuredViews(watcher->result());
  requestLive(); // the operating speed may come from the log's keyphasor
}

void MainWindow::settleMeasuredViews()
{
  if (!m_measuredWatcher)
    return;
  m_measuredWatcher->waitForFinished();
  measuredViewsFinished(m_measuredWatcher);
}

void MainWindow::applyMeasuredViews(MeasuredViews views)
{
  m_measured = std::move(views.summary);
  m_measuredTrace = std::move(views.trace);
  m_measuredSpectrum = std::move(views.spectrum);
  m_measuredOrbits = std::move(views.orbits);
  m_measuredMaps = std::move(views.maps);
  refreshSignalViews();
  refreshModelViews();
  refreshCompare();
}

bool MainWindow::measuredViewsPending() const
{
  return m_measuredWatcher != nullptr;
}

void MainWindow::refreshSignalViews()
{
  ModelViewData::SignalViews views =
    ModelViewData(
      modelViewSources(
        *m_document, m_live, m_attachedData, m_measured, m_measuredOrbits, *m_simulation))
      .withRunSignals({ m_measuredTrace, m_measuredSpectrum, m_measuredMaps });
  m_viewUpdates->post(m_time, [this, trace = std::move(views.trace)] { m_time->setData(trace); });
  m_viewUpdates->post(
    m_spectrum, [this, spectrum = std::move(views.spectrum)] { m_spectrum->setData(spectrum); });
  m_viewUpdates->post(m_waterfall,
                      [this, maps = std::move(views.maps)] { m_waterfall->setDataSets(maps); });
}

void MainWindow::refreshModelViews()
{
  const ModelViewData data(modelViewSources(
    *m_document, m_live, m_attachedData, m_measured, m_measuredOrbits, *m_simulation));
  const views::VectorResponseData vectors = data.vectorResponses();
  m_viewUpdates->post(m_bode, [this, vectors] { m_bode->setData(vectors); });
  m_viewUpdates->post(m_polar, [this, vectors] { m_polar->setData(vectors); });
  m_viewUpdates->post(m_orbit, [this, orbits = data.orbits()] { m_orbit->setData(orbits); });
  m_viewUpdates->post(m_modeShape,
                      [this, shape = data.modeShapes()] { m_modeShape->setData(shape); });
  // The 3D view is not made for an update (an OpenGL widget makes the whole window composite
  // through OpenGL, in software under Xvfb and in VMs): its data wait until its tab is shown.
  m_viewUpdates->post(m_shaftPage,
                      [this, rotor = m_document->rotor(), live = m_live]
                      {
                        m_pendingShaft = ShaftInput{ rotor, live };
                        if (m_shaft)
                          applyShaftInput();
                      });
  refreshCampbell();
}

void MainWindow::refreshCampbell()
{
  const ModelViewData data(modelViewSources(
    *m_document, m_live, m_attachedData, m_measured, m_measuredOrbits, *m_simulation));
  const auto params = m_simulation->parameters();
  // One update for the tab's page: the diagram and its table change together.
  m_viewUpdates->post(m_campbellPage,
                      [this,
                       campbell = data.campbell(params.speedFromRpm, params.speedToRpm),
                       rows = data.criticalSpeedTableRows()]
                      {
                        m_campbell->setData(campbell);
                        m_criticalSpeeds->setRows(rows);
                      });
}

bool MainWindow::attachedMeasurementsPending() const
{
  return m_attached->isLoading();
}

void MainWindow::loadAttachedMeasurements(const model::Rotor& rotor, const QString& filePath)
{
  m_attachedData = {};
  m_attached->load(rotor, filePath);
}

void MainWindow::showAttachedMeasurements(const AttachedMeasurementData& data)
{
  m_attachedData = data;
  if (!data.problems.isEmpty())
  {
    const QString text =
      tr("Measurement not shown: %1").arg(data.problems.join(QStringLiteral("; ")));
    qWarning("%s", qPrintable(text));
    statusBar()->showMessage(text, 30000);
  }
  else if (!data.shown.isEmpty())
    statusBar()->showMessage(
      tr("Measured beside the model: %1").arg(data.shown.join(QStringLiteral("; "))), 15000);
  requestLive(); // the speed grid covers the measured run-up, the orbits its dwell speed
  refreshModelViews();
  // A model opened with its measured run-up and no log: the run-up is what there is to see.
  if (!data.runUps.empty() && !m_document->findLog(m_activeLog) &&
      m_tabs->currentIndex() == TimeTab)
    m_tabs->setCurrentIndex(BodeTab);
}

void MainWindow::refreshCompare()
{
  if (m_measured.hasKeyphasor)
    m_compare->setComparison(m_activeLog, m_measured, m_live);
  else
    m_compare->clearComparison(
      tr("%1 has no keyphasor: import a log with a keyphasor and probe channels to compare.")
        .arg(m_activeLog.isEmpty() ? tr("No log") : m_activeLog));
}

ReportInput MainWindow::reportInput() const
{
  ReportInput input;
  input.project = &m_document->project();
  input.measured = &m_measured;
  input.live = &m_live;
  input.activeLog = m_activeLog;
  input.log = m_document->findLog(m_activeLog);
  flushViewUpdates(nullptr);
  // The comparison names the log its numbers were computed from (the active log may be
  // another one, without a keyphasor).
  input.comparison = m_compare->rows();
  input.comparisonLog = m_compare->logName();
  input.comparisonSpeedRpm = m_compare->speedRpm();
  input.charts = { { tr("Bode"), m_bode },
                   { tr("Orbits"), m_orbit },
                   { tr("Spectrum"), m_spectrum },
                   { tr("Campbell"), m_campbell } };
  return input;
}

bool MainWindow::exportReport(const QString& path, QString* error)
{
  return m_reportExport->exportReport(path, error);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
  if (!m_files->maybeSave())
  {
    event->ignore();
    return;
  }
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState(kStateVersion));
  m_document->discardRecovery();
  event->accept();
}

void MainWindow::keyPressEvent(QKeyEvent* event)
{
  // Reaches the window only when the focused widget did not use the key (an open drop-down
  // or a cell editor closes on Escape and keeps it).
  if (event->key() == Qt::Key_Escape && event->modifiers() == Qt::NoModifier &&
      m_simulation->isRunning())
  {
    m_simulation->cancel();
    event->accept();
    return;
  }
  QMainWindow::keyPressEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  if (event->mimeData()->hasUrls())
    event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event)
{
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile())
      openFile(url.toLocalFile());
  event->acceptProposedAction();
}

} // namespace rotortwin::workbench
