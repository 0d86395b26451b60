#pragma once
/// Faults window: the twin's fault studies on the current rotor and the log chosen at the top,
/// one page each (LoadCasePage, UpdatingPage, FaultIdentificationPage, DiagnosisPage), run one
/// at a time by the job strip under the pages (progress bar, Cancel, status). This class only
/// assembles them: the log choice, the tabs and the strip, and which page hears of what the
/// project changes. Each page edits the options of its study and shows its typed result.

#include <QWidget>

class QComboBox;
class QTabWidget;

namespace rotortwin::workbench
{

class DiagnosisPage;
class FaultIdentificationPage;
class FaultsJobStrip;
class LoadCasePage;
class ProjectDocument;
class UpdatingPage;

class FaultsPanel : public QWidget
{
  Q_OBJECT

public:
  /// The pages in tab order.
  enum Page
  {
    LoadCasePage,
    UpdatingPage,
    IdentificationPage,
    DiagnosisPage,
    PageCount
  };

  FaultsPanel(ProjectDocument* document, QWidget* parent = nullptr);
  ~FaultsPanel() override;

  /// The pages, with their typed results.
  workbench::LoadCasePage* loadCases() const { return m_loadCases; }
  workbench::UpdatingPage* updating() const { return m_updating; }
  workbench::FaultIdentificationPage* identification() const { return m_identification; }
  workbench::DiagnosisPage* diagnosis() const { return m_diagnosis; }
  /// A study runs (or a cancelled one's worker has not returned yet).
  bool isRunning() const;

  /// Select the log the studies use (the main window's active log); ignored when not loaded.
  void setActiveLog(const QString& name);

Q_SIGNALS:
  /// A job of `page` finished (successfully, with an error or cancelled).
  void jobFinished(int page);

private:
  void refreshLogs();
  void refreshModelChoices();
  void setRunning(bool running);

  ProjectDocument* m_document;
  QComboBox* m_logCombo;
  QTabWidget* m_pages;
  FaultsJobStrip* m_jobs;
  workbench::LoadCasePage* m_loadCases = nullptr;
  workbench::UpdatingPage* m_updating = nullptr;
  workbench::FaultIdentificationPage* m_identification = nullptr;
  workbench::DiagnosisPage* m_diagnosis = nullptr;
};

} // namespace rotortwin::workbench
