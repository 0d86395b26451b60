#pragma once
/// Import panel: choose or drop a log file, preview its channels (name, unit, rate, length), map
/// each to a probe of the model or the keyphasor with unit and scale, then import. Problems
/// (unreadable file, bad mapping) are shown in place under the table; the project only changes
/// when the whole log was read and mapped without error. Reading and mapping run on a worker
/// (LogReadJob) with a progress bar and a Cancel button in the panel; a new file chosen while
/// one is read replaces it; a cancelled or failed read leaves the project as it was.

#include "io/RigLog.h"
#include "workbench/Project.h"

#include <QWidget>

#include <memory>

class QLabel;
class QProgressBar;
class QLineEdit;
class QPushButton;
class QDoubleSpinBox;
class QTableWidget;

namespace rotortwin::workbench
{

class LogReadJob;
struct LogReadOutcome;
class ProjectDocument;

class ImportPanel : public QWidget
{
  Q_OBJECT

public:
  enum Column
  {
    ColName,
    ColFileUnit,
    ColRate,
    ColSamples,
    ColRole,
    ColProbe,
    ColUnit,
    ColScale,
    ColumnCount
  };

  explicit ImportPanel(ProjectDocument* document, QWidget* parent = nullptr);

  /// Start reading a file for preview on the worker (Browse, drops, Return in the path field
  /// and the main window's Open call this); the table fills in when it is read.
  void startPreview(const QString& path);
  /// Read a file for preview and wait for it in a local event loop (the window stays live).
  /// Returns false and shows the error in place when the file cannot be read or the read was
  /// cancelled or replaced by another file.
  bool preview(const QString& path);
  /// Start importing the previewed log with the mapping in the table (the Import button).
  /// Returns false and shows the problems in place when the mapping is invalid; the project
  /// then stays unchanged. The log is added when the worker has mapped it (imported()).
  bool importPreviewed();
  /// Whether a file is being read or mapped.
  bool isBusy() const;
  /// Cancel the running read or import (the Cancel button).
  void cancel();
  QPushButton* cancelButton() const { return m_cancel; }
  QProgressBar* progressBar() const { return m_progress; }

  QTableWidget* channelTable() const { return m_table; }
  QPushButton* importButton() const { return m_import; }
  QLineEdit* pathEdit() const { return m_path; }
  QString errorText() const;
  /// The mapping as the table currently states it.
  LogReference currentReference() const;

Q_SIGNALS:
  void imported(const QString& logName);

protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void browse();
  void fillTable();
  void showError(const QString& text);
  void refreshProbeChoices();
  void readFinished(const LogReadOutcome& outcome);
  void importFinished(LogReadJob* job,
                      const LogReference& reference,
                      const LogReadOutcome& outcome);
  void previewRead(std::shared_ptr<const io::RigLog> raw);
  void updateBusy();

  ProjectDocument* m_document;
  QLineEdit* m_path;
  QDoubleSpinBox* m_rate;
  QTableWidget* m_table;
  QLabel* m_error;
  QLabel* m_summary;
  QPushButton* m_import;
  QPushButton* m_cancel;
  QProgressBar* m_progress;
  /// Reads the file for preview; a new file replaces the one being read.
  LogReadJob* m_readJob;
  QString m_readPath;
  /// Imports in flight (one per click on Import; they do not wait for each other).
  QList<LogReadJob*> m_importJobs;
  std::shared_ptr<const io::RigLog> m_raw;
  QString m_rawPath;
};

} // namespace rotortwin::workbench
