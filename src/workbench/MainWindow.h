#pragma once
/// The workbench's main window: dockable panels (import, modal identification, model editor,
/// simulation, compare, undo history) around a central tab area of views (time traces, orbits,
/// spectra, Bode, polar, Campbell, waterfall, mode shapes, 3D shaft). The dock layout is
/// remembered in QSettings. Measured curves come from the active log through the signal
/// library; model curves from the live steady-state response (recomputed on every model edit,
/// coalesced) and from the runs checked in the simulation panel.

#include "views/ViewData.h"
#include "workbench/AttachedMeasurements.h"
#include "workbench/MeasurementSummary.h"
#include "workbench/ProjectDocument.h"
#include "workbench/ProjectFileReactions.h"
#include "workbench/ReportWriter.h"
#include "workbench/SteadyStateModel.h"

#include <QFutureWatcher>
#include <QMainWindow>
#include <QTranslator>

#include <functional>
#include <optional>

class QAction;
class QComboBox;
class QKeySequence;
class QLabel;
class QMenu;
class QTabWidget;
class QUndoView;

namespace rotortwin::views
{
class ChartViewBase;
class TimeTraceView;
class OrbitView;
class SpectrumView;
class BodeView;
class PolarView;
class CampbellView;
class WaterfallView;
class ModeShapeView;
class ShaftView;
} // namespace rotortwin::views

namespace rotortwin::workbench
{

class ImportPanel;
struct UndoRedoActions;
class ModalPanel;
class ModelEditorPanel;
class SimulationPanel;
class ComparePanel;
class CriticalSpeedTable;
class BalancingPanel;
class FaultsPanel;
class LiveTuner;
class ViewUpdateQueue;
class AttachedMeasurementLoader;
class SettingsReaction;
class ReportExportReaction;

/// What the views show of the active log (MainWindow::refreshMeasuredViews, on a worker).
struct MeasuredViews
{
  MeasurementSummary summary;
  views::TimeTraceData trace;
  views::SpectrumData spectrum;
  std::vector<views::OrbitCurve> orbits;
  std::vector<views::WaterfallData> maps;
};

class MainWindow : public QMainWindow
{
  Q_OBJECT

public:
  /// Central view tabs, in order.
  enum ViewTab
  {
    TimeTab,
    OrbitTab,
    SpectrumTab,
    BodeTab,
    PolarTab,
    CampbellTab,
    WaterfallTab,
    ModeShapeTab,
    ShaftTab
  };

  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  ProjectDocument* document() { return m_document; }
  /// Open a model (.rotor.json), a project (.rotortwin.json) or a log (anything else: shown in
  /// the import panel, read there on a worker; true once the read has started). Returns false
  /// with a message box (unless quiet) on failure.
  bool openFile(const QString& path, bool quiet = false);
  bool openModel(const QString& path, bool quiet = false);
  bool openProject(const QString& path, bool quiet = false);
  bool saveProject(const QString& path, bool quiet = false);
  /// Import a log with the mapping guessed from channel names (command line, first-minute
  /// sample, tests). The file is read and mapped on a worker with progress and Cancel in the
  /// status bar while a local event loop keeps the window live; returns whether it was added.
  bool importLogDirect(const QString& path, bool quiet = false);
  /// Offer the recovery file of a crashed session, if any (a dialog unless `accept` is given),
  /// and read it on a worker with a progress dialog. Returns true when the recovered project is
  /// now open (then nothing else should be opened over it).
  bool offerRecovery(std::optional<bool> accept = std::nullopt);
  /// Says in the status bar that `files` (the command line's) were not opened over the
  /// recovered project.
  void noteNotOpenedOverRecovery(const QStringList& files);

  QTabWidget* viewTabs() const { return m_tabs; }
  views::ChartViewBase* chartView(ViewTab tab) const;
  /// The views, brought up to date first (a hidden view gets its data late, ViewUpdateQueue).
  views::BodeView* bodeView() const;
  views::OrbitView* orbitView() const;
  views::CampbellView* campbellView() const;
  views::ShaftView* shaftView() const;
  /// Whether a hidden view still waits for data posted to it.
  bool viewUpdatesPending() const;
  /// Whether the active log's spectra, maps and orbits are still being computed.
  bool measuredViewsPending() const;
  /// The critical speeds of the checked runs and the live model, below the Campbell diagram.
  CriticalSpeedTable* criticalSpeedTable() const;
  ImportPanel* importPanel() const { return m_import; }
  ModelEditorPanel* modelEditor() const { return m_editor; }
  SimulationPanel* simulationPanel() const { return m_simulation; }
  ComparePanel* comparePanel() const { return m_compare; }
  FaultsPanel* faultsPanel() const { return m_faults; }
  BalancingPanel* balancingPanel() const { return m_balancing; }
  QDockWidget* faultsDock() const { return m_faultsDock; }
  ModalPanel* modalPanel() const { return m_modal; }
  LiveTuner* liveTuner() const { return m_tuner; }
  /// The measurements the open model names (model file field `measurements`), as read.
  const AttachedMeasurementData& attachedMeasurements() const { return m_attachedData; }
  /// Whether the model's measurements are still being read.
  bool attachedMeasurementsPending() const;
  /// The latest model response shown (live tuning).
  const SteadyStateResult& liveResult() const { return m_live; }
  /// Name of the log the views show.
  QString activeLogName() const;
  void setActiveLog(const QString& name);

  /// Run `job` once, in the event loop, right after the window's first paint (at the latest
  /// kFirstPaintWaitMs after this call): what is slow to open waits until the user sees a
  /// window.
  void afterFirstPaint(std::function<void()> job);
  static constexpr int kFirstPaintWaitMs = 2000;

  /// Export the report (HTML or PDF by extension) with the current views.
  bool exportReport(const QString& path, QString* error = nullptr);

Q_SIGNALS:
  /// The views were redrawn with a new live result (after a model edit).
  void liveViewsUpdated();

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  /// Escape cancels a running simulation when no widget took the key.
  void keyPressEvent(QKeyEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void changeEvent(QEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

private:
  template<class View>
  View* upToDate(View* view) const
  {
    flushViewUpdates(view);
    return view;
  }
  void flushViewUpdates(QWidget* view) const;
  void firstPaintDone();
  views::ShaftView* ensureShaftView();
  /// Give the 3D view the latest model and live result posted for it.
  void applyShaftInput();
  void createViews();
  void createDocks();
  /// Sizes the docks in proportion to the window (until the user arranges them).
  void fitDocks();
  /// The menus, their reactions and the tool bar.
  void createActions();
  /// The tool bar's actions, made with the menus.
  struct ToolbarActions
  {
    QAction* open = nullptr;
    QAction* save = nullptr;
    QAction* import = nullptr;
    QAction* undo = nullptr;
    QAction* redo = nullptr;
    QAction* run = nullptr;
    QAction* report = nullptr;
  };
  /// An action of `menu` (its text comes from retranslate).
  QAction* menuAction(QMenu* menu,
                      const QString& objectName,
                      const QString& icon,
                      const QKeySequence& shortcut);
  ToolbarActions createFileMenu();
  UndoRedoActions createEditMenu();
  /// Returns the Run action.
  QAction* createAnalysisMenu();
  void createToolbar(const ToolbarActions& actions);
  void retranslate();
  void updateTitle();
  void requestLive();
  void showLive(const SteadyStateResult& result);
  void refreshMeasuredViews();
  void applyMeasuredViews(MeasuredViews views);
  void measuredViewsFinished(QFutureWatcher<MeasuredViews>* watcher);
  /// Wait for the computation in flight and show its result now.
  void settleMeasuredViews();
  /// Time traces, spectra and run-up maps: the active log's and those of the checked
  /// speed-control runs.
  void refreshSignalViews();
  void refreshModelViews();
  void refreshCampbell();
  /// A run has finished: its view comes to the front showing it (Bode for an unbalance sweep,
  /// time traces and its run-up map for a time response, mode shapes, Campbell with its
  /// critical speeds selected in the table).
  void showRun(int runIndex);
  void refreshCompare();
  /// Read the measurements the model file `filePath` names for `rotor` (on a worker; an empty
  /// path clears them).
  void loadAttachedMeasurements(const model::Rotor& rotor, const QString& filePath);
  void showAttachedMeasurements(const AttachedMeasurementData& data);
  /// What opening and saving ask of the window (ProjectFileReactions).
  ProjectFileReactions::WindowHooks fileHooks();
  /// The report's input as the window shows it, every view brought up to date first.
  ReportInput reportInput() const;
  /// The dock that holds `panel`.
  QDockWidget* dockOf(QWidget* panel) const;

  ProjectDocument* m_document;
  LiveTuner* m_tuner;
  /// The window's language, installed by m_settings; a member so that it outlives the widgets.
  QTranslator m_translator;
  SettingsReaction* m_settings = nullptr;
  ProjectFileReactions* m_files = nullptr;
  ReportExportReaction* m_reportExport = nullptr;
  QTabWidget* m_tabs = nullptr;
  ViewUpdateQueue* m_viewUpdates = nullptr;
  views::TimeTraceView* m_time = nullptr;
  views::OrbitView* m_orbit = nullptr;
  views::SpectrumView* m_spectrum = nullptr;
  views::BodeView* m_bode = nullptr;
  views::PolarView* m_polar = nullptr;
  views::CampbellView* m_campbell = nullptr;
  views::WaterfallView* m_waterfall = nullptr;
  views::ModeShapeView* m_modeShape = nullptr;
  /// The 3D tab's page; its ShaftView is made on first use (ensureShaftView).
  QWidget* m_shaftPage = nullptr;
  views::ShaftView* m_shaft = nullptr;
  /// What the 3D view shows next (kept until the view exists).
  struct ShaftInput
  {
    model::Rotor rotor;
    SteadyStateResult live;
  };
  std::optional<ShaftInput> m_pendingShaft;
  CriticalSpeedTable* m_criticalSpeeds = nullptr;
  /// The Campbell tab's page: the diagram over its critical-speed table.
  QWidget* m_campbellPage = nullptr;
  ImportPanel* m_import = nullptr;
  ModalPanel* m_modal = nullptr;
  ModelEditorPanel* m_editor = nullptr;
  SimulationPanel* m_simulation = nullptr;
  ComparePanel* m_compare = nullptr;
  FaultsPanel* m_faults = nullptr;
  QDockWidget* m_faultsDock = nullptr;
  BalancingPanel* m_balancing = nullptr;
  QDockWidget* m_balancingDock = nullptr;
  QUndoView* m_undoView = nullptr;
  QComboBox* m_logCombo = nullptr;
  QLabel* m_unitsLabel = nullptr;
  QLabel* m_modelLabel = nullptr;
  QLabel* m_liveLabel = nullptr;
  QMenu* m_recentMenu = nullptr;
  QMenu* m_fileMenu = nullptr;
  QMenu* m_editMenu = nullptr;
  QMenu* m_viewMenu = nullptr;
  QMenu* m_analysisMenu = nullptr;
  QMenu* m_helpMenu = nullptr;
  QList<QDockWidget*> m_docks;
  SteadyStateResult m_live;
  AttachedMeasurementLoader* m_attached = nullptr;
  AttachedMeasurementData m_attachedData;
  MeasurementSummary m_measured;
  /// The active log's signal views in the display unit (recomputed when the log changes).
  views::TimeTraceData m_measuredTrace;
  views::SpectrumData m_measuredSpectrum;
  std::vector<views::OrbitCurve> m_measuredOrbits;
  std::vector<views::WaterfallData> m_measuredMaps;
  QString m_activeLog;
  qint64 m_liveRequestedNs = 0;
  std::vector<std::function<void()>> m_afterFirstPaint;
  bool m_painted = false;
  /// The computation of the active log's views in flight (nullptr: none).
  QFutureWatcher<MeasuredViews>* m_measuredWatcher = nullptr;
  bool m_fitDocksOnShow = false;
  bool m_userArrangedDocks = false;
};

} // namespace rotortwin::workbench
