#include "workbench/FaultsPanel.h"
#include "core/Conventions.h"

#include "signal/Diagnosis.h"
#include "sim/ParameterPath.h"
#include "sim/RotorAssembler.h"
#include "sim/faults/FaultModel.h"
#include "twin/NxVectors.h"
#include "twin/TwinDiagnosis.h"
#include "views/ResidualMapView.h"
#include "views/TornadoView.h"
#include "workbench/MeasurementSummary.h"
#include "workbench/ProjectDocument.h"
#include "workbench/WorkerPool.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHash>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMetaObject>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <cmath>
#include <complex>
#include <ctime>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace rotortwin::workbench
{

namespace
{

using sim::faults::EquivalentLoad;
using sim::faults::FaultForceIdentifier;
using sim::faults::HarmonicMeasurement;
using sim::faults::OrderIdentification;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The thesis load cases' descriptions (sim::faults::thesisLoadCases, English in the library)
/// in the user's language; another description is shown as it is.
QString thesisCaseDescription(const std::string& name, const std::string& description)
{
  const QHash<QString, QString> known = {
    { QStringLiteral("LC1"), FaultsPanel::tr("both bearings, kxx and kyy (k1 = k2)") },
    { QStringLiteral("LC2"), FaultsPanel::tr("bearing 1 (index 0) kxx") },
    { QStringLiteral("LC3"), FaultsPanel::tr("bearing 2 (index 1) kxx") },
    { QStringLiteral("LC4"), FaultsPanel::tr("bearing 1 (index 0) kyy") },
    { QStringLiteral("LC5"), FaultsPanel::tr("bearing 2 (index 1) kyy") },
  };
  const QString key = QString::fromStdString(name);
  return known.contains(key) ? known.value(key) : QString::fromStdString(description);
}

double wrapDeg(double deg)
{
  return wrapDeg360(deg);
}

/// The angle of z counter-clockwise from +x in degrees [0, 360) (not a phase lag).
double degOf(std::complex<double> z)
{
  return wrapDeg360(degFromRad(std::arg(z)));
}

bool finite(std::complex<double> z)
{
  return std::isfinite(z.real()) && std::isfinite(z.imag());
}

QString um(double metres)
{
  return std::isfinite(metres) ? QString::number(metres * 1e6, 'f', metres < 1e-5 ? 3 : 2)
                               : QStringLiteral("-");
}

QString num(double v, int digits = 4)
{
  return std::isfinite(v) ? QString::number(v, 'g', digits) : QStringLiteral("-");
}

QTableWidgetItem* cell(const QString& text, bool numeric = false)
{
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  if (numeric)
    item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

void prepareTable(QTableWidget* table, const QStringList& headers)
{
  table->clear();
  table->setColumnCount(static_cast<int>(headers.size()));
  table->setHorizontalHeaderLabels(headers);
  table->setRowCount(0);
}

/// The measured nx vectors of a log at the model's probes (model probe order), in metres.
struct MeasuredVectors
{
  QString logName;
  double speedRpm = 0.0;
  std::size_t revolutions = 0;
  std::vector<std::string> probes;
  std::vector<std::complex<double>> oneX, twoX; ///< NaN where the log has no such probe
  std::size_t measured = 0;
  QStringList notes; ///< what was left out, and why
};

/// Runs on the worker: the 1x and 2x vectors at the model's probes through the twin's one
/// measurement (twin::measureNxVectors, its default orders and samples per revolution). Throws
/// std::runtime_error naming what is missing.
MeasuredVectors measuredVectors(const LoadedLog& log, const model::Rotor& rotor)
{
  const std::string name = log.reference.name.toStdString();
  twin::NxVectorOptions options;
  options.orders = { 1, 2 };
  if (!log.log->keyphasorChannel)
    throw std::runtime_error("log '" + name +
                             "': no keyphasor channel: 1x vectors need one (map "
                             "it in the import panel)");
  const twin::NxVectorResult v =
    twin::measureNxVectors(*log.log, rotor, options, probeChannelsOf(log), "log '" + name + "'");
  MeasuredVectors out;
  out.logName = log.reference.name;
  out.speedRpm = v.speedRpm;
  out.revolutions = v.revolutions;
  out.measured = v.measuredCount;
  for (const auto& p : v.probes)
  {
    out.probes.push_back(p.probe);
    out.oneX.push_back(p.phasorM[0]);
    out.twoX.push_back(p.phasorM[1]);
  }
  for (const auto& n : v.notes)
    out.notes << QString::fromStdString(n);
  return out;
}

/// Parameters a user may pick: every bearing coefficient, disk mass, unbalance and material
/// constant of the rotor, and the "every bearing" ties.
struct PathChoice
{
  QString path;
  QString label;
  /// Why the path cannot be used with this rotor ("" when it can): the entry is listed
  /// greyed out with this text, never dropped in silence.
  QString problem;
};

std::vector<PathChoice> parameterChoices(const model::Rotor& rotor)
{
  std::vector<PathChoice> out;
  auto add = [&](const QString& path, const QString& what)
  {
    try
    {
      const sim::ParameterPath p(path.toStdString(), rotor);
      out.push_back(
        { path, QStringLiteral("%1  (%2 = %3)").arg(path, what).arg(p.value(rotor), 0, 'g', 5) });
    }
    catch (const std::exception& e)
    {
      out.push_back(
        { path, QStringLiteral("%1  (%2)").arg(path, what), QString::fromStdString(e.what()) });
    }
  };
  const QStringList bearingKeys = {
    QStringLiteral("kxx_n_per_m"),         QStringLiteral("kyy_n_per_m"),
    QStringLiteral("cxx_n_s_per_m"),       QStringLiteral("cyy_n_s_per_m"),
    QStringLiteral("k_rot_x_n_m_per_rad"), QStringLiteral("k_rot_y_n_m_per_rad")
  };
  for (std::size_t b = 0; b < rotor.bearings.size(); ++b)
    for (const QString& key : bearingKeys)
      add(QStringLiteral("bearings/%1/%2").arg(b).arg(key),
          QString::fromStdString(rotor.bearings[b].name));
  if (rotor.bearings.size() > 1)
    for (const QString& key : bearingKeys)
      add(QStringLiteral("bearings/*/%1").arg(key), QObject::tr("every bearing"));
  for (std::size_t d = 0; d < rotor.disks.size(); ++d)
    add(QStringLiteral("disks/%1/mass_kg").arg(d), QString::fromStdString(rotor.disks[d].name));
  for (std::size_t u = 0; u < rotor.unbalances.size(); ++u)
    add(QStringLiteral("unbalances/%1/magnitude_kg_m").arg(u),
        QString::fromStdString(rotor.unbalances[u].name));
  for (std::size_t m = 0; m < rotor.materials.size(); ++m)
  {
    add(QStringLiteral("materials/%1/youngs_modulus_pa").arg(m),
        QString::fromStdString(rotor.materials[m].name));
    add(QStringLiteral("materials/%1/density_kg_per_m3").arg(m),
        QString::fromStdString(rotor.materials[m].name));
  }
  return out;
}

/// The disk or bearing at a position (within 1 mm), else the node.
QString elementAt(const model::Rotor& rotor, double zM, std::size_t node)
{
  for (const auto& d : rotor.disks)
    if (std::abs(d.positionM - zM) < 1e-3)
      return QObject::tr("disk %1").arg(QString::fromStdString(d.name));
  for (const auto& b : rotor.bearings)
    if (std::abs(b.positionM - zM) < 1e-3)
      return QObject::tr("bearing %1").arg(QString::fromStdString(b.name));
  return QObject::tr("node %1").arg(node);
}

/// Monte Carlo baseline one node at a time, so the worker reports progress and sees Cancel
/// between nodes. Node k draws from seed + k (reproducible, independent of the others).
OrderIdentification monteCarloByNode(const FaultForceIdentifier& identifier,
                                     const OrderIdentification& leastSquares,
                                     const sim::faults::MonteCarloSearchOptions& options,
                                     const AnalysisContext& ctx,
                                     double progressFrom,
                                     double progressTo)
{
  OrderIdentification out;
  out.order = leastSquares.order;
  out.load = leastSquares.load;
  const std::size_t n = leastSquares.candidates.size();
  for (std::size_t k = 0; k < n; ++k)
  {
    ctx.check();
    sim::faults::MonteCarloSearchOptions o = options;
    o.seed = options.seed + k;
    const OrderIdentification one =
      identifier.monteCarlo(out.order, out.load, o, { leastSquares.candidates[k].node });
    out.candidates.push_back(one.bestFit());
    out.evaluations += one.evaluations;
    out.measurementCount = one.measurementCount;
    out.method = one.method;
    if (out.candidates.back().relativeResidual < out.candidates[out.best].relativeResidual)
      out.best = out.candidates.size() - 1;
    if (ctx.progress)
      ctx.progress(progressFrom + (progressTo - progressFrom) * double(k + 1) / double(n));
  }
  return out;
}

QString loadName(EquivalentLoad load)
{
  switch (load)
  {
    case EquivalentLoad::Unbalance:
      return QObject::tr("unbalance");
    case EquivalentLoad::Force:
      return QObject::tr("force");
    case EquivalentLoad::ForceAndMoment:
      return QObject::tr("force and moment");
  }
  return {};
}

/// The best fit in physical terms: unbalance in g mm at its angle (from +x towards +y at t = 0,
/// as model::Unbalance::phaseDeg), forces in N with the phase of fx = |Fx| cos(n Omega t + p).
void describeFit(const OrderIdentification& id, QString& magnitude, QString& angle, QString& brief)
{
  const auto& p = id.bestFit().parameters;
  if (id.load == EquivalentLoad::Unbalance && p.size() > 0)
  {
    magnitude = QObject::tr("%1 g mm").arg(std::abs(p(0)) * 1e6, 0, 'g', 4);
    angle = QString::number(degOf(p(0)), 'f', 1);
    brief = QStringLiteral("%1 ∠%2°").arg(magnitude, angle);
    return;
  }
  if (p.size() > 0)
    brief =
      QStringLiteral("Fx %1 N ∠%2°").arg(std::abs(p(0)), 0, 'g', 3).arg(degOf(p(0)), 0, 'f', 0);
  const char* names[] = { "Fx", "Fy", "Mx", "My" };
  QStringList m, a;
  for (Eigen::Index k = 0; k < p.size() && k < 4; ++k)
  {
    m << QStringLiteral("%1 %2 %3")
           .arg(QLatin1String(names[k]))
           .arg(std::abs(p(k)), 0, 'g', 3)
           .arg(k < 2 ? QStringLiteral("N") : QStringLiteral("N m"));
    a << QStringLiteral("%1 %2").arg(QLatin1String(names[k])).arg(degOf(p(k)), 0, 'f', 0);
  }
  magnitude = m.join(QStringLiteral(", "));
  angle = a.join(QStringLiteral(", "));
}

struct SweepJob
{
  sim::faults::SweepResult result;
  QStringList notes;
};
struct UpdateJob
{
  sim::updating::UpdateResult result;
  std::vector<sim::updating::UpdateTarget> targets;
  QStringList notes;
};
/// What a cancelled update hands back (the run's result is never partial: there is none).
struct UpdateCancelledJob
{
  int iterationsDone = 0;
};
struct IdentificationJob
{
  FaultIdentificationRun run;
  QStringList notes;
};
struct DiagnosisJob
{
  FaultDiagnosisRun run;
  QStringList notes;
};

/// The panel's run record of the twin's diagnosis result (sources in the user's language).
FaultDiagnosisRun diagnosisRunOf(const twin::TwinDiagnosisResult& r, const QString& logName)
{
  FaultDiagnosisRun run;
  run.logName = logName;
  run.speedRpm = r.speedRpm;
  run.speedSource = QObject::tr(r.speedSource.c_str());
  run.residuals = r.residuals;
  for (const auto& f : r.findings)
  {
    run.findings.push_back(f.finding);
    run.sources.push_back(QObject::tr(twin::toString(f.source)));
  }
  return run;
}

} // namespace

// ---------------------------------------------------------------------------------------------

FaultsPanel::FaultsPanel(ProjectDocument* document, QWidget* parent)
  : QWidget(parent)
  , m_document(document)
  , m_pages(new QTabWidget(this))
  , m_logCombo(new QComboBox(this))
  , m_progress(new QProgressBar(this))
  , m_cancel(new QPushButton(QIcon(QStringLiteral(":/icons/cancel.svg")), tr("Cancel"), this))
  , m_status(new QLabel(this))
{
  setObjectName(QStringLiteral("FaultsPanel"));
  for (int i = 0; i < PageCount; ++i)
  {
    auto* label = new QLabel(this);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->hide();
    m_messages.push_back(label);
  }
  m_pages->addTab(buildLoadCasePage(), tr("Load cases"));
  m_pages->addTab(buildUpdatingPage(), tr("Updating"));
  m_pages->addTab(buildIdentificationPage(), tr("Fault identification"));
  m_pages->addTab(buildDiagnosisPage(), tr("Diagnosis"));

  m_logCombo->setToolTip(tr("The measured run the studies compare the model with (it needs probe "
                            "channels and a keyphasor)"));
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_cancel->setEnabled(false);
  m_status->setWordWrap(true);

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Measured log:"), this));
  top->addWidget(m_logCombo, 1);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(m_progress, 1);
  bottom->addWidget(m_cancel);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(m_pages, 1);
  layout->addLayout(bottom);
  layout->addWidget(m_status);

  connect(m_cancel, &QPushButton::clicked, this, &FaultsPanel::cancel);
  connect(&m_watcher, &QFutureWatcher<FaultsJobOutcome>::finished, this, &FaultsPanel::jobDone);
  // The diagnosis shown belongs to one log: choosing another one clears it.
  connect(m_logCombo,
          &QComboBox::currentIndexChanged,
          this,
          [this]
          {
            clearDiagnosis();
            refreshDiagnosisChannels();
          });
  connect(m_document, &ProjectDocument::logsChanged, this, &FaultsPanel::refreshLogs);
  connect(m_document, &ProjectDocument::rotorChanged, this, &FaultsPanel::refreshModelChoices);
  connect(m_document, &ProjectDocument::modesChanged, this, &FaultsPanel::refreshTargets);
  refreshLogs();
  refreshModelChoices();
}

FaultsPanel::~FaultsPanel()
{
  if (m_cancelFlag)
    m_cancelFlag->store(true);
  m_watcher.waitForFinished();
}

// --- pages -----------------------------------------------------------------------------------

QWidget* FaultsPanel::buildLoadCasePage()
{
  auto* page = new QWidget(this);
  m_caseTable = new QTableWidget(0, 3, page);
  m_caseTable->setHorizontalHeaderLabels(
    { tr("Case"), tr("Parameter paths (comma-separated, scaled together)"), tr("Description") });
  m_caseTable->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  m_caseTable->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
  m_caseTable->horizontalHeader()->setSectionResizeMode(2, QHeaderView::ResizeToContents);
  m_caseTable->setWordWrap(false);
  m_caseTable->verticalHeader()->setDefaultSectionSize(m_caseTable->fontMetrics().height() + 8);
  m_caseTable->verticalHeader()->hide();
  m_caseTable->setToolTip(tr("Checked cases are run; every path of a case is multiplied by the "
                             "same increment"));
  m_casePath = new QComboBox(page);
  m_casePath->setEditable(true);
  m_casePath->setInsertPolicy(QComboBox::NoInsert);
  m_casePath->setToolTip(tr("Any model parameter path, e.g. bearings/0/kxx_n_per_m, "
                            "disks/*/mass_kg, materials/0/youngs_modulus_pa"));
  auto* addButton = new QPushButton(tr("Add case"), page);
  auto* removeButton = new QPushButton(tr("Remove case"), page);
  auto* thesisButton = new QPushButton(tr("Thesis LC1–LC5"), page);
  m_increments = new QLineEdit(QStringLiteral("1.05, 1.10, 1.15, 1.20, 1.25, 1.30"), page);
  m_increments->setToolTip(tr("Factors on the nominal value, separated by commas"));
  m_measuredSource = new QComboBox(page);
  m_measuredSource->addItem(tr("Selected log (1x at its measured speed)"), MeasuredFromLog);
  m_measuredSource->addItem(tr("Thesis digest, 20 Hz run (1200 rpm)"), MeasuredThesisDigest);
  m_measuredSource->addItem(tr("None (amplitudes only, at the speed below)"), MeasuredNone);
  m_speed = new QDoubleSpinBox(page);
  m_speed->setRange(1.0, 100000.0);
  m_speed->setDecimals(0);
  m_speed->setSuffix(tr(" rpm"));
  m_speed->setValue(1200.0);
  m_runLoadCases =
    new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Run study"), page);
  m_exportCsv = new QPushButton(tr("Export CSV..."), page);
  m_exportCsv->setEnabled(false);
  m_tornadoProbe = new QComboBox(page);
  m_tornadoProbe->addItem(tr("largest change (any probe)"));
  m_loadCaseTable = new QTableWidget(page);
  m_loadCaseTable->verticalHeader()->hide();
  m_loadCaseTable->setAlternatingRowColors(true);
  m_tornado = new views::TornadoView(page);
  m_tornado->setObjectName(QStringLiteral("TornadoView"));
  m_tornado->setMinimumHeight(260);

  auto* caseButtons = new QHBoxLayout;
  caseButtons->addWidget(m_casePath, 1);
  caseButtons->addWidget(addButton);
  caseButtons->addWidget(removeButton);
  caseButtons->addWidget(thesisButton);
  auto* form = new QFormLayout;
  form->addRow(tr("Increments:"), m_increments);
  form->addRow(tr("Measured run:"), m_measuredSource);
  form->addRow(tr("Speed:"), m_speed);
  auto* run = new QHBoxLayout;
  run->addWidget(m_runLoadCases);
  run->addWidget(m_exportCsv);
  run->addStretch(1);
  run->addWidget(new QLabel(tr("Tornado for:"), page));
  run->addWidget(m_tornadoProbe);
  auto* splitter = new QSplitter(Qt::Vertical, page);
  splitter->addWidget(m_loadCaseTable);
  splitter->addWidget(m_tornado);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(m_caseTable);
  layout->addLayout(caseButtons);
  layout->addLayout(form);
  layout->addLayout(run);
  layout->addWidget(m_messages[LoadCasePage]);
  layout->addWidget(splitter, 1);
  m_caseTable->setMaximumHeight(170);

  connect(m_runLoadCases, &QPushButton::clicked, this, &FaultsPanel::runLoadCases);
  connect(thesisButton, &QPushButton::clicked, this, &FaultsPanel::setThesisCases);
  connect(addButton,
          &QPushButton::clicked,
          this,
          [this]
          {
            const QString path = m_casePath->currentData().toString().isEmpty()
                                   ? m_casePath->currentText().trimmed()
                                   : m_casePath->currentData().toString();
            if (path.isEmpty())
              return;
            addCase(tr("Case %1").arg(m_caseTable->rowCount() + 1), path, QString());
          });
  connect(removeButton,
          &QPushButton::clicked,
          this,
          [this]
          {
            if (m_caseTable->currentRow() >= 0)
              m_caseTable->removeRow(m_caseTable->currentRow());
          });
  connect(m_exportCsv,
          &QPushButton::clicked,
          this,
          [this]
          {
            QString path = QFileDialog::getSaveFileName(
              this, tr("Export load-case table"), QString(), tr("CSV table (*.csv)"));
            if (path.isEmpty())
              return;
            if (!path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive))
              path += QStringLiteral(".csv");
            QString error;
            if (!exportLoadCaseCsv(path, &error))
              setPageMessage(LoadCasePage, error, true);
            else
              setPageMessage(LoadCasePage, tr("Table written to %1.").arg(path), false);
          });
  connect(m_measuredSource,
          &QComboBox::currentIndexChanged,
          this,
          [this] { m_speed->setEnabled(m_measuredSource->currentData().toInt() == MeasuredNone); });
  m_speed->setEnabled(false);
  connect(m_tornadoProbe, &QComboBox::currentIndexChanged, this, [this] { showTornado(); });
  return page;
}

QWidget* FaultsPanel::buildUpdatingPage()
{
  auto* page = new QWidget(this);
  m_updateParameters = new QListWidget(page);
  m_updateParameters->setToolTip(tr("Checked parameters are fitted (log-parametrised, so they "
                                    "stay positive)"));
  m_extraPath = new QLineEdit(page);
  m_extraPath->setPlaceholderText(tr("another parameter path, e.g. disks/*/mass_kg"));
  auto* addPath = new QPushButton(tr("Add"), page);
  m_updateTargets = new QTableWidget(0, 3, page);
  m_updateTargets->setHorizontalHeaderLabels({ tr("Target"), tr("Value"), tr("Weight") });
  m_updateTargets->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  m_updateTargets->verticalHeader()->hide();
  m_runUpdate = new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Run update"), page);
  m_apply = new QPushButton(tr("Apply to model"), page);
  m_apply->setEnabled(false);
  m_apply->setToolTip(tr("One undoable model edit (Ctrl+Z restores the model)"));
  m_estimateTable = new QTableWidget(page);
  m_estimateTable->verticalHeader()->hide();
  m_correlationTable = new QTableWidget(page);
  m_residualTable = new QTableWidget(page);
  m_residualTable->verticalHeader()->hide();
  m_updateWarnings = new QLabel(page);
  m_updateWarnings->setWordWrap(true);

  auto* choose = new QSplitter(Qt::Horizontal, page);
  auto* left = new QWidget(choose);
  auto* leftLayout = new QVBoxLayout(left);
  leftLayout->setContentsMargins(0, 0, 0, 0);
  leftLayout->addWidget(new QLabel(tr("Parameters:"), left));
  leftLayout->addWidget(m_updateParameters, 1);
  auto* extra = new QHBoxLayout;
  extra->addWidget(m_extraPath, 1);
  extra->addWidget(addPath);
  leftLayout->addLayout(extra);
  auto* right = new QWidget(choose);
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(new QLabel(tr("Targets (identified modes, measured 1x vectors):"), right));
  rightLayout->addWidget(m_updateTargets, 1);
  choose->addWidget(left);
  choose->addWidget(right);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_runUpdate);
  buttons->addWidget(m_apply);
  buttons->addStretch(1);
  auto* results = new QTabWidget(page);
  results->addTab(m_estimateTable, tr("Parameters"));
  results->addTab(m_correlationTable, tr("Correlation"));
  results->addTab(m_residualTable, tr("Residuals"));
  auto* splitter = new QSplitter(Qt::Vertical, page);
  splitter->addWidget(choose);
  splitter->addWidget(results);
  auto* layout = new QVBoxLayout(page);
  layout->addWidget(splitter, 1);
  layout->addLayout(buttons);
  layout->addWidget(m_messages[UpdatingPage]);
  layout->addWidget(m_updateWarnings);

  connect(m_runUpdate, &QPushButton::clicked, this, &FaultsPanel::runUpdate);
  connect(m_apply, &QPushButton::clicked, this, &FaultsPanel::applyUpdate);
  connect(addPath,
          &QPushButton::clicked,
          this,
          [this]
          {
            const QString path = m_extraPath->text().trimmed();
            if (path.isEmpty())
              return;
            try
            {
              sim::ParameterPath(path.toStdString(), m_document->rotor());
            }
            catch (const std::exception& e)
            {
              setPageMessage(UpdatingPage, QString::fromStdString(e.what()), true);
              return;
            }
            QStringList checked;
            for (int i = 0; i < m_updateParameters->count(); ++i)
              if (m_updateParameters->item(i)->checkState() == Qt::Checked)
                checked << m_updateParameters->item(i)->data(Qt::UserRole).toString();
            setUpdateParameters(checked << path);
            m_extraPath->clear();
          });
  return page;
}

QWidget* FaultsPanel::buildIdentificationPage()
{
  auto* page = new QWidget(this);
  m_order1 = new QCheckBox(tr("1x as an unbalance"), page);
  m_order1->setChecked(true);
  m_order2 = new QCheckBox(tr("2x as"), page);
  m_order2->setChecked(true);
  m_order2Load = new QComboBox(page);
  m_order2Load->addItem(tr("force (e.g. misalignment)"), int(EquivalentLoad::Force));
  m_order2Load->addItem(tr("force and moment"), int(EquivalentLoad::ForceAndMoment));
  m_monteCarlo = new QCheckBox(tr("Monte Carlo baseline (thesis), samples per node:"), page);
  m_monteCarlo->setChecked(true);
  m_mcSamples = new QSpinBox(page);
  m_mcSamples->setRange(10, 1000000);
  m_mcSamples->setValue(3000);
  m_runIdentification =
    new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Identify"), page);
  m_identificationTable = new QTableWidget(page);
  m_identificationTable->verticalHeader()->hide();
  m_residualMap = new views::ResidualMapView(page);
  m_residualMap->setObjectName(QStringLiteral("ResidualMapView"));

  auto* orders = new QHBoxLayout;
  orders->addWidget(m_order1);
  orders->addWidget(m_order2);
  orders->addWidget(m_order2Load);
  orders->addStretch(1);
  auto* mc = new QHBoxLayout;
  mc->addWidget(m_monteCarlo);
  mc->addWidget(m_mcSamples);
  mc->addStretch(1);
  mc->addWidget(m_runIdentification);
  auto* splitter = new QSplitter(Qt::Vertical, page);
  splitter->addWidget(m_residualMap);
  splitter->addWidget(m_identificationTable);
  splitter->setStretchFactor(0, 3);
  splitter->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(page);
  layout->addLayout(orders);
  layout->addLayout(mc);
  layout->addWidget(m_messages[IdentificationPage]);
  layout->addWidget(splitter, 1);
  connect(m_runIdentification, &QPushButton::clicked, this, &FaultsPanel::runIdentification);
  return page;
}

QWidget* FaultsPanel::buildDiagnosisPage()
{
  auto* page = new QWidget(this);
  m_threshold = new QDoubleSpinBox(page);
  m_threshold->setRange(1.0, 1000.0);
  m_threshold->setDecimals(0);
  m_threshold->setValue(25.0);
  m_threshold->setSuffix(tr(" % of the twin (at least 2 µm)"));
  m_runDiagnosis = new QPushButton(QIcon(QStringLiteral(":/icons/run.svg")), tr("&Diagnose"), page);
  m_findingsTable = new QTableWidget(page);
  m_findingsTable->verticalHeader()->hide();
  m_findingsTable->setWordWrap(true);
  m_monitorTable = new QTableWidget(page);
  m_monitorTable->verticalHeader()->hide();
  m_diagnosisFor = new QLabel(page);
  m_diagnosisFor->setObjectName(QStringLiteral("diagnosisSubject"));
  m_diagnosisFor->setWordWrap(true);

  // Rolling-element bearing defects (envelope analysis, signal::diagnoseBearing): the geometry
  // is the user's (a bearing table, e.g. SKF 6205: 9 balls, 0.3126 in on 1.537 in pitch); no
  // field has a default, nothing is assumed.
  m_bearingGroup = new QGroupBox(tr("Bearing defects (envelope analysis)"), page);
  m_bearingGroup->setObjectName(QStringLiteral("diagnosisBearing"));
  m_bearingGroup->setCheckable(true);
  m_bearingGroup->setChecked(false);
  m_bearingGroup->setToolTip(tr("Checked: the spectral rules also look for outer-race, "
                                "inner-race, ball and cage defect lines of this bearing"));
  m_bearingElements = new QSpinBox(m_bearingGroup);
  m_bearingElements->setObjectName(QStringLiteral("bearingElements"));
  m_bearingElements->setRange(0, 200);
  m_bearingElements->setValue(0);
  auto length = [this](const char* name)
  {
    auto* s = new QDoubleSpinBox(m_bearingGroup);
    s->setObjectName(QLatin1String(name));
    s->setRange(0.0, 1e4);
    s->setDecimals(4);
    s->setValue(0.0);
    s->setToolTip(tr("Any length unit, the same for the element and the pitch diameter"));
    return s;
  };
  m_bearingElementDiameter = length("bearingElementDiameter");
  m_bearingPitchDiameter = length("bearingPitchDiameter");
  m_bearingContactAngle = new QDoubleSpinBox(m_bearingGroup);
  m_bearingContactAngle->setObjectName(QStringLiteral("bearingContactAngle"));
  m_bearingContactAngle->setRange(0.0, 89.9);
  m_bearingContactAngle->setDecimals(1);
  m_bearingContactAngle->setSuffix(QStringLiteral(" °"));
  auto* geometry = new QFormLayout(m_bearingGroup);
  geometry->addRow(tr("Rolling elements:"), m_bearingElements);
  geometry->addRow(tr("Element diameter:"), m_bearingElementDiameter);
  geometry->addRow(tr("Pitch diameter:"), m_bearingPitchDiameter);
  geometry->addRow(tr("Contact angle:"), m_bearingContactAngle);

  m_diagnosisSpeed = new QDoubleSpinBox(page);
  m_diagnosisSpeed->setObjectName(QStringLiteral("diagnosisSpeed"));
  m_diagnosisSpeed->setRange(0.0, 1e6);
  m_diagnosisSpeed->setDecimals(1);
  m_diagnosisSpeed->setSuffix(tr(" rpm"));
  m_diagnosisSpeed->setSpecialValueText(tr("from the keyphasor or the file"));
  m_diagnosisSpeed->setToolTip(
    tr("Shaft speed for the spectral and bearing rules of a log without a keyphasor"));
  m_diagnosisChannel = new QComboBox(page);
  m_diagnosisChannel->setObjectName(QStringLiteral("diagnosisChannel"));
  m_diagnosisChannel->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  m_diagnosisChannel->setMinimumContentsLength(12);
  auto* inputs = new QFormLayout;
  inputs->addRow(tr("Residual threshold:"), m_threshold);
  inputs->addRow(tr("Shaft speed:"), m_diagnosisSpeed);
  inputs->addRow(tr("Spectral rules on:"), m_diagnosisChannel);
  auto* row = new QHBoxLayout;
  row->addLayout(inputs, 1);
  row->addWidget(m_bearingGroup, 1);
  row->addWidget(m_runDiagnosis, 0, Qt::AlignBottom);
  auto* splitter = new QSplitter(Qt::Vertical, page);
  splitter->addWidget(m_findingsTable);
  splitter->addWidget(m_monitorTable);
  auto* layout = new QVBoxLayout(page);
  layout->addLayout(row);
  layout->addWidget(m_messages[DiagnosisPage]);
  layout->addWidget(m_diagnosisFor);
  layout->addWidget(new QLabel(tr("Findings (residual monitor and spectral rules):"), page));
  layout->addWidget(splitter, 1);
  connect(m_runDiagnosis, &QPushButton::clicked, this, &FaultsPanel::runDiagnosis);
  return page;
}

// --- model and log choices ---------------------------------------------------------------------

void FaultsPanel::refreshLogs()
{
  const QString current = m_logCombo->currentText();
  m_logCombo->blockSignals(true);
  m_logCombo->clear();
  for (const LoadedLog& l : m_document->logs())
  {
    m_logCombo->addItem(l.reference.name);
    if (l.reference.simulated)
      m_logCombo->setItemData(m_logCombo->count() - 1,
                              tr("A run produced by the twin itself, not a measurement"),
                              Qt::ToolTipRole);
  }
  const int i = m_logCombo->findText(current);
  m_logCombo->setCurrentIndex(i >= 0 ? i : m_logCombo->count() - 1);
  m_logCombo->blockSignals(false);
  if (m_logCombo->currentText() != current)
    clearDiagnosis();
  refreshDiagnosisChannels();
}

void FaultsPanel::refreshDiagnosisChannels()
{
  const QString current = m_diagnosisChannel->currentData().toString();
  m_diagnosisChannel->clear();
  m_diagnosisChannel->addItem(tr("every channel"), QString());
  if (const LoadedLog* log = m_document->findLog(m_logCombo->currentText()); log && log->log)
    for (std::size_t c = 0; c < log->log->channels.size(); ++c)
      if (!log->log->keyphasorChannel || *log->log->keyphasorChannel != c)
      {
        const QString name = QString::fromStdString(log->log->channels[c].name);
        m_diagnosisChannel->addItem(name, name);
      }
  const int i = m_diagnosisChannel->findData(current);
  m_diagnosisChannel->setCurrentIndex(i >= 0 ? i : 0);
}

void FaultsPanel::setActiveLog(const QString& name)
{
  const int i = m_logCombo->findText(name);
  if (i >= 0)
    m_logCombo->setCurrentIndex(i);
}

void FaultsPanel::refreshModelChoices()
{
  const model::Rotor& rotor = m_document->rotor();
  const auto choices = parameterChoices(rotor);
  m_casePath->clear();
  for (const PathChoice& c : choices)
  {
    if (!c.problem.isEmpty())
      continue; // listed with its reason on the updating page; no case can scale it
    m_casePath->addItem(c.label, c.path);
  }

  QStringList checked;
  for (int i = 0; i < m_updateParameters->count(); ++i)
    if (m_updateParameters->item(i)->checkState() == Qt::Checked)
      checked << m_updateParameters->item(i)->data(Qt::UserRole).toString();
  if (m_updateParameters->count() == 0 && !rotor.unbalances.empty())
    checked << QStringLiteral("unbalances/0/magnitude_kg_m");
  setUpdateParameters(checked);
  refreshTargets();
  // A model opened after the panel was made: the thesis cases when they apply, and no message
  // left over from the model before.
  if (m_caseTable->rowCount() == 0)
  {
    if (rotor.bearings.size() == 2)
      setThesisCases();
    else
      setPageMessage(LoadCasePage, QString(), false);
  }
}

void FaultsPanel::setUpdateParameters(const QStringList& paths)
{
  const model::Rotor& rotor = m_document->rotor();
  auto choices = parameterChoices(rotor);
  for (const QString& p : paths)
    if (std::none_of(
          choices.begin(), choices.end(), [&](const PathChoice& c) { return c.path == p; }))
    {
      try
      {
        sim::ParameterPath pp(p.toStdString(), rotor);
        choices.push_back(
          { p, QStringLiteral("%1  (= %2)").arg(p).arg(pp.value(rotor), 0, 'g', 5) });
      }
      catch (const std::exception& e)
      {
        choices.push_back({ p, p, QString::fromStdString(e.what()) });
      }
    }
  m_updateParameters->clear();
  QStringList unusable;
  for (const PathChoice& c : choices)
  {
    auto* item = new QListWidgetItem(c.label, m_updateParameters);
    item->setData(Qt::UserRole, c.path);
    if (!c.problem.isEmpty())
    {
      // Listed, greyed out, with the reason: a path asked for is never dropped in silence.
      item->setFlags(item->flags() & ~(Qt::ItemIsEnabled | Qt::ItemIsUserCheckable));
      item->setToolTip(c.problem);
      item->setText(tr("%1 — cannot be fitted: %2").arg(c.label, c.problem));
      if (paths.contains(c.path))
        unusable << c.path;
      continue;
    }
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(paths.contains(c.path) ? Qt::Checked : Qt::Unchecked);
  }
  if (!unusable.isEmpty())
    setPageMessage(UpdatingPage,
                   tr("Not in this model, left out: %1").arg(unusable.join(QStringLiteral(", "))),
                   true);
}

void FaultsPanel::refreshTargets()
{
  // Keep the user's choices (checked, weight) by target key.
  QHash<QString, QPair<bool, QString>> kept;
  for (int r = 0; r < m_updateTargets->rowCount(); ++r)
    if (auto* item = m_updateTargets->item(r, 0))
      kept.insert(item->data(Qt::UserRole + 2).toString(),
                  { item->checkState() == Qt::Checked,
                    m_updateTargets->item(r, 2) ? m_updateTargets->item(r, 2)->text()
                                                : QStringLiteral("1") });
  m_updateTargets->setRowCount(0);
  auto addRow = [&](const QString& key,
                    const QString& text,
                    const QString& value,
                    const QVariantMap& data,
                    bool on)
  {
    const int r = m_updateTargets->rowCount();
    m_updateTargets->insertRow(r);
    auto* item = cell(text);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    const auto k = kept.find(key);
    item->setCheckState((k != kept.end() ? k->first : on) ? Qt::Checked : Qt::Unchecked);
    item->setData(Qt::UserRole, data);
    item->setData(Qt::UserRole + 2, key);
    m_updateTargets->setItem(r, 0, item);
    m_updateTargets->setItem(r, 1, cell(value, true));
    auto* weight = new QTableWidgetItem(k != kept.end() ? k->second : QStringLiteral("1"));
    weight->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    m_updateTargets->setItem(r, 2, weight);
  };
  const auto& modes = m_document->project().modes;
  for (int i = 0; i < modes.size(); ++i)
  {
    const IdentifiedMode& m = modes[i];
    const QString where =
      m.channelName.isEmpty() ? m.logName : m.logName + QStringLiteral(", ") + m.channelName;
    addRow(
      QStringLiteral("f%1").arg(i),
      tr("Natural frequency (%1)").arg(where),
      tr("%1 Hz").arg(m.naturalFrequencyHz, 0, 'f', 3),
      { { QStringLiteral("kind"), QStringLiteral("frequency") }, { QStringLiteral("mode"), i } },
      true);
    if (m.dampingRatio > 0.0)
      addRow(
        QStringLiteral("z%1").arg(i),
        tr("Damping ratio of the %1 Hz mode (%2)").arg(m.naturalFrequencyHz, 0, 'f', 2).arg(where),
        QString::number(m.dampingRatio, 'g', 3),
        { { QStringLiteral("kind"), QStringLiteral("damping") }, { QStringLiteral("mode"), i } },
        false);
  }
  for (const auto& p : m_document->rotor().probes)
  {
    const QString name = QString::fromStdString(p.name);
    addRow(
      QStringLiteral("v:") + name,
      tr("1x vector at %1 (selected log)").arg(name),
      tr("from the log"),
      { { QStringLiteral("kind"), QStringLiteral("vector") }, { QStringLiteral("probe"), name } },
      true);
  }
  m_updateTargets->resizeColumnToContents(1);
}

void FaultsPanel::setThesisCases()
{
  m_caseTable->setRowCount(0);
  try
  {
    for (const auto& c : sim::faults::thesisLoadCases(m_document->rotor()))
    {
      QStringList paths;
      for (const auto& p : c.paths)
        paths << QString::fromStdString(p);
      addCase(QString::fromStdString(c.name),
              paths.join(QStringLiteral(", ")),
              thesisCaseDescription(c.name, c.description));
    }
    setPageMessage(LoadCasePage, QString(), false);
  }
  catch (const std::exception& e)
  {
    setPageMessage(LoadCasePage, QString::fromStdString(e.what()), true);
  }
}

void FaultsPanel::addCase(const QString& name, const QString& paths, const QString& description)
{
  const int r = m_caseTable->rowCount();
  m_caseTable->insertRow(r);
  auto* n = new QTableWidgetItem(name);
  n->setFlags(n->flags() | Qt::ItemIsUserCheckable);
  n->setCheckState(Qt::Checked);
  m_caseTable->setItem(r, 0, n);
  m_caseTable->setItem(r, 1, new QTableWidgetItem(paths));
  m_caseTable->setItem(r, 2, new QTableWidgetItem(description));
}

void FaultsPanel::setPageMessage(Page page, const QString& text, bool error)
{
  QLabel* label = m_messages.at(page);
  label->setText(text);
  label->setStyleSheet(error ? QStringLiteral("color: #b00020; font-weight: bold;")
                             : QStringLiteral("color: #404040;"));
  label->setProperty("error", error);
  label->setVisible(!text.isEmpty());
}

QString FaultsPanel::pageMessage(Page page) const
{
  return m_messages.at(page)->text();
}

QString FaultsPanel::statusText() const
{
  return m_status->text();
}

// --- the worker ------------------------------------------------------------------------------

void FaultsPanel::setRunning(bool running)
{
  for (auto* b : { m_runLoadCases, m_runUpdate, m_runIdentification, m_runDiagnosis })
    b->setEnabled(!running);
  m_cancel->setEnabled(running);
  if (running)
    m_apply->setEnabled(false);
  else
    m_apply->setEnabled(m_update.has_value());
}

void FaultsPanel::startJob(Page page, const QString& what, Work work, Done done)
{
  if (m_watcher.isRunning())
    return;
  m_runningPage = page;
  m_runningWhat = what;
  m_done = std::move(done);
  m_cancelFlag = std::make_shared<std::atomic<bool>>(false);
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_progress->setFormat(QStringLiteral("%p%"));
  m_updateIteration = -1;
  m_status->setText(tr("Running %1 ...").arg(what));
  setRunning(true);
  QPointer<QProgressBar> bar = m_progress;
  AnalysisContext ctx;
  ctx.cancel = m_cancelFlag.get();
  ctx.progress = [bar](double f)
  {
    QMetaObject::invokeMethod(
      bar,
      [bar, f]
      {
        if (!bar)
          return;
        if (f < 0.0)
          bar->setRange(0, 0); // busy: the step has no progress of its own
        else
        {
          bar->setRange(0, 1000);
          bar->setValue(static_cast<int>(std::clamp(f, 0.0, 1.0) * 1000));
        }
      },
      Qt::QueuedConnection);
  };
  auto flag = m_cancelFlag; // keeps the flag alive for the worker
  m_watcher.setFuture(QtConcurrent::run(workerPool(),
                                        [work = std::move(work), ctx, flag]() -> FaultsJobOutcome
                                        {
                                          FaultsJobOutcome out;
                                          QElapsedTimer timer;
                                          timer.start();
                                          const auto threadCpuMs = []
                                          {
                                            timespec ts{};
                                            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
                                            return static_cast<double>(ts.tv_sec) * 1e3 +
                                                   static_cast<double>(ts.tv_nsec) * 1e-6;
                                          };
                                          const double cpu0 = threadCpuMs();
                                          try
                                          {
                                            out.value = work(ctx);
                                            if (flag->load())
                                              out.cancelled = true;
                                          }
                                          catch (const AnalysisCancelled&)
                                          {
                                            out.cancelled = true;
                                          }
                                          catch (const std::exception& e)
                                          {
                                            out.error = QString::fromStdString(e.what());
                                          }
                                          out.elapsedMs =
                                            static_cast<double>(timer.nsecsElapsed()) * 1e-6;
                                          out.cpuMs = threadCpuMs() - cpu0;
                                          return out;
                                        }));
}

void FaultsPanel::cancel()
{
  if (!m_watcher.isRunning() || !m_cancelFlag)
    return;
  m_cancelFlag->store(true);
  m_status->setText(m_runningPage == UpdatingPage
                      ? tr("Cancelling: the optimiser stops at its next model evaluation; the "
                           "previous result stays ...")
                      : tr("Cancelling ..."));
}

void FaultsPanel::showUpdateProgress(int iteration,
                                     int maxIterations,
                                     double cost,
                                     double costBefore,
                                     double fraction)
{
  // Reports queued by a run that has since ended (or by a Cancel in progress) are dropped.
  if (!m_watcher.isRunning() || m_runningPage != UpdatingPage || !m_cancelFlag ||
      m_cancelFlag->load())
    return;
  m_progress->setRange(0, 1000);
  m_progress->setValue(static_cast<int>(std::clamp(fraction, 0.0, 1.0) * 1000.0));
  m_progress->setFormat(tr("iteration %1 of at most %2").arg(iteration).arg(maxIterations));
  m_updateIteration = iteration;
  m_status->setText(tr("Running model update: iteration %1 (at most %2), cost %3 (start %4) ...")
                      .arg(iteration)
                      .arg(maxIterations)
                      .arg(cost, 0, 'g', 4)
                      .arg(costBefore, 0, 'g', 4));
}

void FaultsPanel::jobDone()
{
  const FaultsJobOutcome out = m_watcher.result();
  m_progress->setRange(0, 1000);
  const Page page = m_runningPage;
  Done done = std::move(m_done);
  m_done = nullptr;
  m_progress->setFormat(QStringLiteral("%p%"));
  m_updateIteration = -1;
  if (out.cancelled)
  {
    m_progress->setValue(0);
    if (const auto* c = std::any_cast<UpdateCancelledJob>(&out.value))
      m_status->setText(tr("Cancelled: %1 after %2 iteration(s); the previous result stays.")
                          .arg(m_runningWhat)
                          .arg(c->iterationsDone));
    else
      m_status->setText(tr("Cancelled: %1; nothing was changed.").arg(m_runningWhat));
  }
  else if (!out.error.isEmpty())
  {
    m_progress->setValue(0);
    m_status->setText(tr("Failed: %1 (the message is shown on its page).").arg(m_runningWhat));
    setPageMessage(page, out.error, true);
  }
  else
  {
    m_progress->setValue(1000);
    m_status->setText(tr("Done: %1 in %2 ms (CPU %3 ms).")
                        .arg(m_runningWhat)
                        .arg(out.elapsedMs, 0, 'f', 0)
                        .arg(out.cpuMs, 0, 'f', 0));
    try
    {
      if (done)
        done(out.value);
    }
    catch (const std::exception& e)
    {
      setPageMessage(page, QString::fromStdString(e.what()), true);
    }
  }
  setRunning(false);
  Q_EMIT jobFinished(page);
}

// --- shared checks ---------------------------------------------------------------------------

namespace
{
/// What is missing for a study that needs the measured vectors; empty when nothing is.
QString missingForMeasured(const ProjectDocument& doc, const QString& logName)
{
  if (doc.rotor().probes.empty())
    return QObject::tr("The model has no probes: add the rig's probes in the Model panel (the "
                       "measured vectors are compared probe by probe).");
  if (doc.logs().empty() || logName.isEmpty())
    return QObject::tr("No log loaded: import a run with probe channels and a keyphasor (File > "
                       "Import log).");
  const LoadedLog* log = doc.findLog(logName);
  if (!log || !log->log)
    return QObject::tr("Log '%1' is no longer loaded.").arg(logName);
  if (!log->log->keyphasorChannel)
    return QObject::tr("Log '%1' has no keyphasor channel: map one in the Import panel (the 1x "
                       "and 2x vectors need the shaft angle).")
      .arg(logName);
  bool anyProbe = false;
  for (const auto& m : log->reference.channels)
    anyProbe = anyProbe || m.role == ChannelMapping::Role::Probe;
  if (!anyProbe)
    return QObject::tr("Log '%1' has no channel mapped to a model probe: map the probe channels "
                       "in the Import panel.")
      .arg(logName);
  return {};
}
} // namespace

// --- load cases ------------------------------------------------------------------------------

void FaultsPanel::runLoadCases()
{
  if (isRunning())
    return;
  setPageMessage(LoadCasePage, QString(), false);
  const model::Rotor rotor = m_document->rotor();
  if (rotor.probes.empty())
    return setPageMessage(LoadCasePage,
                          tr("The model has no probes: the study reports the 1x amplitude at each "
                             "probe (add probes in the Model panel)."),
                          true);
  if (rotor.unbalances.empty())
    return setPageMessage(LoadCasePage,
                          tr("The model has no unbalance: the study scales the model's unbalance "
                             "response (add one in the Model panel)."),
                          true);
  sim::faults::SweepConfig config;
  for (int r = 0; r < m_caseTable->rowCount(); ++r)
  {
    auto* n = m_caseTable->item(r, 0);
    if (!n || n->checkState() != Qt::Checked)
      continue;
    sim::faults::LoadCase c;
    c.name = n->text().trimmed().toStdString();
    const QString paths = m_caseTable->item(r, 1) ? m_caseTable->item(r, 1)->text() : QString();
    for (const QString& p : paths.split(QLatin1Char(','), Qt::SkipEmptyParts))
      if (!p.trimmed().isEmpty())
        c.paths.push_back(p.trimmed().toStdString());
    if (auto* d = m_caseTable->item(r, 2))
      c.description = d->text().toStdString();
    if (c.paths.empty())
      return setPageMessage(
        LoadCasePage, tr("Case '%1' has no parameter path.").arg(n->text()), true);
    config.cases.push_back(c);
  }
  if (config.cases.empty())
    return setPageMessage(LoadCasePage, tr("No load case is checked."), true);
  for (const QString& t : m_increments->text().split(QRegularExpression(QStringLiteral("[,;\\s]+")),
                                                     Qt::SkipEmptyParts))
  {
    bool ok = false;
    const double f = t.toDouble(&ok);
    if (!ok || !(f > 0.0) || !std::isfinite(f))
      return setPageMessage(
        LoadCasePage, tr("Increment '%1' is not a positive number.").arg(t), true);
    config.increments.push_back(f);
  }
  if (config.increments.empty())
    return setPageMessage(
      LoadCasePage, tr("No increment given (e.g. 1.05, 1.10, ... 1.30)."), true);

  const int source = m_measuredSource->currentData().toInt();
  std::optional<sim::faults::MeasuredAmplitudes> measured;
  std::optional<LoadedLog> log;
  config.speedRpm = m_speed->value();
  if (source == MeasuredThesisDigest)
  {
    measured = sim::faults::digestMeasured20Hz();
    config.speedRpm = measured->speedRpm;
  }
  else if (source == MeasuredFromLog)
  {
    const QString missing = missingForMeasured(*m_document, m_logCombo->currentText());
    if (!missing.isEmpty())
      return setPageMessage(LoadCasePage, missing, true);
    log = *m_document->findLog(m_logCombo->currentText());
  }
  try
  {
    sim::faults::LoadCaseStudy check(rotor, config); // validates the paths and increments
  }
  catch (const std::exception& e)
  {
    return setPageMessage(LoadCasePage, QString::fromStdString(e.what()), true);
  }

  startJob(
    LoadCasePage,
    tr("load-case study"),
    [rotor, config, measured, log](const AnalysisContext& ctx) -> std::any
    {
      SweepJob job;
      sim::faults::SweepConfig c = config;
      std::optional<sim::faults::MeasuredAmplitudes> m = measured;
      if (log)
      {
        const MeasuredVectors v = measuredVectors(*log, rotor);
        job.notes = v.notes;
        c.speedRpm = v.speedRpm;
        sim::faults::MeasuredAmplitudes a;
        a.speedRpm = v.speedRpm;
        for (std::size_t p = 0; p < v.probes.size(); ++p)
          if (finite(v.oneX[p]))
          {
            a.probes.push_back(v.probes[p]);
            a.amplitudeM.push_back(std::abs(v.oneX[p]));
          }
        m = a;
      }
      const sim::faults::LoadCaseStudy study(rotor, c);
      std::vector<sim::faults::SweepItem> items;
      const std::size_t n = study.itemCount();
      for (std::size_t i = 0; i < n; ++i)
      {
        ctx.check();
        items.push_back(study.runItem(i));
        ctx.progress(double(i + 1) / double(n));
      }
      job.result = sim::faults::finishSweep(c, study.probeNames(), std::move(items), m);
      return job;
    },
    [this](const std::any& v)
    {
      const auto& job = std::any_cast<const SweepJob&>(v);
      m_sweep = job.result;
      setPageMessage(LoadCasePage, job.notes.join(QLatin1Char('\n')), false);
      showSweep();
    });
}

void FaultsPanel::showSweep()
{
  if (!m_sweep)
    return;
  const sim::faults::SweepResult& r = *m_sweep;
  const bool withErrors = r.measured.has_value();
  QStringList headers = { tr("Case"), tr("Factor") };
  for (const auto& p : r.probes)
  {
    const QString name = QString::fromStdString(p);
    headers << tr("%1 [µm]").arg(name);
    if (withErrors)
      headers << tr("%1 error [%]").arg(name);
  }
  prepareTable(m_loadCaseTable, headers);
  m_loadCaseTable->setRowCount(static_cast<int>(r.items.size()));
  for (std::size_t i = 0; i < r.items.size(); ++i)
  {
    const auto& item = r.items[i];
    const int row = static_cast<int>(i);
    const QString name =
      item.caseIndex < 0
        ? tr("baseline")
        : QString::fromStdString(r.config.cases[static_cast<std::size_t>(item.caseIndex)].name);
    m_loadCaseTable->setItem(row, 0, cell(name));
    m_loadCaseTable->setItem(row, 1, cell(QString::number(item.factor, 'f', 2), true));
    int col = 2;
    for (std::size_t p = 0; p < r.probes.size(); ++p)
    {
      m_loadCaseTable->setItem(
        row, col++, cell(um(p < item.amplitudeM.size() ? item.amplitudeM[p] : kNaN), true));
      if (withErrors)
      {
        const double e =
          i < r.errorPercent.size() && p < r.errorPercent[i].size() ? r.errorPercent[i][p] : kNaN;
        auto* c = cell(std::isfinite(e) ? QString::number(e, 'f', 1) : QStringLiteral("-"), true);
        if (std::isfinite(e) && std::abs(e) > 20.0)
          c->setBackground(QColor(255, 225, 225));
        m_loadCaseTable->setItem(row, col++, c);
      }
    }
  }
  m_loadCaseTable->resizeColumnsToContents();
  m_exportCsv->setEnabled(true);

  const QString current = m_tornadoProbe->currentText();
  m_tornadoProbe->blockSignals(true);
  while (m_tornadoProbe->count() > 1)
    m_tornadoProbe->removeItem(1);
  for (const auto& p : r.probes)
    m_tornadoProbe->addItem(QString::fromStdString(p));
  const int keep = m_tornadoProbe->findText(current);
  m_tornadoProbe->setCurrentIndex(keep >= 0 ? keep : 0);
  m_tornadoProbe->blockSignals(false);
  showTornado();
}

void FaultsPanel::showTornado()
{
  if (!m_sweep)
    return;
  const sim::faults::SweepResult& r = *m_sweep;
  const int probe = m_tornadoProbe->currentIndex() - 1; // -1: largest change of any probe
  views::TornadoData data;
  const auto [lo, hi] = std::minmax_element(r.config.increments.begin(), r.config.increments.end());
  data.lowName = QStringLiteral("×%1").arg(*lo, 0, 'f', 2);
  data.highName = QStringLiteral("×%1").arg(*hi, 0, 'f', 2);
  data.quantity = tr("Change of 1x amplitude");
  data.title = probe < 0 ? tr("Sensitivity at %1 rpm (probe with the largest change)")
                             .arg(r.config.speedRpm, 0, 'f', 0)
                         : tr("Sensitivity at %1 rpm, probe %2")
                             .arg(r.config.speedRpm, 0, 'f', 0)
                             .arg(m_tornadoProbe->currentText());
  for (const auto& row : r.tornado)
  {
    std::size_t p = 0;
    if (probe >= 0)
      p = static_cast<std::size_t>(probe);
    else
      for (std::size_t k = 1; k < row.highChangePercent.size(); ++k)
        if (std::abs(row.highChangePercent[k]) > std::abs(row.highChangePercent[p]))
          p = k;
    views::TornadoBar bar;
    bar.label = QString::fromStdString(row.caseName);
    if (probe < 0 && p < r.probes.size())
      bar.label += QStringLiteral(" (%1)").arg(QString::fromStdString(r.probes[p]));
    bar.low = p < row.lowChangePercent.size() ? row.lowChangePercent[p] : kNaN;
    bar.high = p < row.highChangePercent.size() ? row.highChangePercent[p] : kNaN;
    data.bars.push_back(bar);
  }
  if (probe >= 0)
    std::stable_sort(data.bars.begin(),
                     data.bars.end(),
                     [](const views::TornadoBar& a, const views::TornadoBar& b)
                     {
                       return std::max(std::abs(a.low), std::abs(a.high)) >
                              std::max(std::abs(b.low), std::abs(b.high));
                     });
  m_tornado->setData(std::move(data));
}

bool FaultsPanel::exportLoadCaseCsv(const QString& path, QString* error) const
{
  if (!m_sweep)
  {
    if (error)
      *error = tr("No load-case result to export: run the study first.");
    return false;
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
  {
    if (error)
      *error = tr("Cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  file.write(QByteArray::fromStdString(sim::faults::sweepResultCsv(*m_sweep)));
  if (!file.commit())
  {
    if (error)
      *error = tr("Cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

// --- updating --------------------------------------------------------------------------------

void FaultsPanel::runUpdate()
{
  if (isRunning())
    return;
  setPageMessage(UpdatingPage, QString(), false);
  const model::Rotor rotor = m_document->rotor();
  std::vector<std::string> paths;
  for (int i = 0; i < m_updateParameters->count(); ++i)
    if (m_updateParameters->item(i)->checkState() == Qt::Checked)
      paths.push_back(m_updateParameters->item(i)->data(Qt::UserRole).toString().toStdString());
  if (paths.empty())
    return setPageMessage(UpdatingPage, tr("No parameter is checked."), true);

  std::vector<sim::updating::UpdateTarget> fixedTargets;
  std::vector<std::pair<std::string, double>> vectorProbes; // probe, weight
  const auto& modes = m_document->project().modes;
  for (int r = 0; r < m_updateTargets->rowCount(); ++r)
  {
    auto* item = m_updateTargets->item(r, 0);
    if (!item || item->checkState() != Qt::Checked)
      continue;
    bool ok = false;
    const double weight =
      m_updateTargets->item(r, 2) ? m_updateTargets->item(r, 2)->text().toDouble(&ok) : 1.0;
    if (!ok || !(weight > 0.0) || !std::isfinite(weight))
      return setPageMessage(
        UpdatingPage, tr("The weight of '%1' is not a positive number.").arg(item->text()), true);
    const QVariantMap d = item->data(Qt::UserRole).toMap();
    const QString kind = d.value(QStringLiteral("kind")).toString();
    if (kind == QLatin1String("vector"))
    {
      vectorProbes.emplace_back(d.value(QStringLiteral("probe")).toString().toStdString(), weight);
      continue;
    }
    const int mi = d.value(QStringLiteral("mode")).toInt();
    if (mi < 0 || mi >= modes.size())
      continue;
    const IdentifiedMode& m = modes[mi];
    sim::updating::UpdateTarget t;
    t.weight = weight;
    t.speedRpm = 0.0; // hammer test on the standing rotor
    t.frequencyHz = m.naturalFrequencyHz;
    const QString ch = m.channelName.trimmed().toLower();
    t.direction = ch.startsWith(QLatin1Char('x'))   ? "x"
                  : ch.startsWith(QLatin1Char('y')) ? "y"
                                                    : "any";
    if (kind == QLatin1String("damping"))
    {
      t.kind = sim::updating::UpdateTarget::Kind::Damping;
      t.dampingRatio = m.dampingRatio;
    }
    fixedTargets.push_back(t);
  }
  if (fixedTargets.empty() && vectorProbes.empty())
    return setPageMessage(UpdatingPage, tr("No target is checked."), true);
  std::optional<LoadedLog> log;
  if (!vectorProbes.empty())
  {
    const QString missing = missingForMeasured(*m_document, m_logCombo->currentText());
    if (!missing.isEmpty())
      return setPageMessage(UpdatingPage, missing, true);
    if (rotor.unbalances.empty())
      return setPageMessage(UpdatingPage,
                            tr("The model has no unbalance: 1x vector targets compare the model's "
                               "unbalance response with the log (add one, or uncheck them)."),
                            true);
    log = *m_document->findLog(m_logCombo->currentText());
  }

  QPointer<FaultsPanel> self = this;
  startJob(
    UpdatingPage,
    tr("model update"),
    [rotor, paths, fixedTargets, vectorProbes, log, self](const AnalysisContext& ctx) -> std::any
    {
      UpdateJob job;
      std::vector<sim::updating::UpdateTarget> targets = fixedTargets;
      if (log)
      {
        const MeasuredVectors v = measuredVectors(*log, rotor);
        job.notes = v.notes;
        for (const auto& [probe, weight] : vectorProbes)
        {
          const auto it = std::find(v.probes.begin(), v.probes.end(), probe);
          const std::size_t p = static_cast<std::size_t>(it - v.probes.begin());
          if (it == v.probes.end() || !finite(v.oneX[p]) || !(std::abs(v.oneX[p]) > 0.0))
            continue;
          sim::updating::UpdateTarget t;
          t.kind = sim::updating::UpdateTarget::Kind::Vector;
          t.weight = weight;
          t.probe = probe;
          t.speedRpm = v.speedRpm;
          t.amplitudeM = std::abs(v.oneX[p]);
          t.phaseDeg = degOf(std::conj(v.oneX[p])); // phasor A e^{-i phi}
          targets.push_back(t);
        }
      }
      if (targets.empty())
        throw std::runtime_error("no usable target: the log has none of the checked probes");
      job.targets = targets;
      const sim::updating::ModelUpdater updater(rotor, paths, targets);
      // The optimiser polls the flag per model evaluation (each trial step, each Jacobian
      // parameter), so Cancel ends the run within one iteration; it reports every iteration.
      sim::updating::UpdateOptions options;
      options.cancelRequested = [&ctx] { return ctx.cancel && ctx.cancel->load(); };
      options.progress = [self](const sim::updating::UpdateProgress& u)
      {
        QMetaObject::invokeMethod(
          self.data(),
          [self, u]
          {
            if (self)
              self->showUpdateProgress(
                u.iteration, u.maxIterations, u.cost, u.costBefore, u.fraction);
          },
          Qt::QueuedConnection);
      };
      try
      {
        job.result = updater.run(options);
      }
      catch (const sim::updating::UpdateCancelled& e)
      {
        return UpdateCancelledJob{ e.iterationsDone() };
      }
      ctx.check();
      return job;
    },
    [this, rotor](const std::any& v)
    {
      const auto& job = std::any_cast<const UpdateJob&>(v);
      m_update = job.result;
      m_updateInput = rotor;
      // Show the measured vectors the fit used beside their targets.
      for (const auto& t : job.targets)
        if (t.kind == sim::updating::UpdateTarget::Kind::Vector)
          for (int r = 0; r < m_updateTargets->rowCount(); ++r)
            if (auto* item = m_updateTargets->item(r, 0);
                item && item->data(Qt::UserRole + 2).toString() ==
                          QStringLiteral("v:") + QString::fromStdString(t.probe))
              m_updateTargets->setItem(r,
                                       1,
                                       cell(tr("%1 µm ∠%2° at %3 rpm")
                                              .arg(t.amplitudeM * 1e6, 0, 'f', 2)
                                              .arg(t.phaseDeg, 0, 'f', 0)
                                              .arg(t.speedRpm, 0, 'f', 0),
                                            true));
      m_updateTargets->resizeColumnToContents(1);
      setPageMessage(UpdatingPage, job.notes.join(QLatin1Char('\n')), false);
      showUpdate();
    });
}

void FaultsPanel::showUpdate()
{
  if (!m_update)
    return;
  const auto& r = *m_update;
  prepareTable(m_estimateTable,
               { tr("Parameter"),
                 tr("Initial"),
                 tr("Updated"),
                 tr("Change [%]"),
                 tr("Std dev"),
                 tr("Std dev [%]"),
                 tr("Identifiable") });
  m_estimateTable->setRowCount(static_cast<int>(r.parameters.size()));
  QStringList names;
  for (std::size_t i = 0; i < r.parameters.size(); ++i)
  {
    const auto& p = r.parameters[i];
    const int row = static_cast<int>(i);
    names << QString::fromStdString(p.path);
    m_estimateTable->setItem(row, 0, cell(QString::fromStdString(p.path)));
    m_estimateTable->setItem(row, 1, cell(num(p.initial, 5), true));
    m_estimateTable->setItem(row, 2, cell(num(p.value, 5), true));
    m_estimateTable->setItem(row, 3, cell(num((p.value / p.initial - 1.0) * 100.0, 3), true));
    m_estimateTable->setItem(row, 4, cell(num(p.standardDeviation, 3), true));
    m_estimateTable->setItem(
      row, 5, cell(num(p.standardDeviation / std::abs(p.value) * 100.0, 3), true));
    auto* id = cell(p.identifiable ? tr("yes") : tr("NO"));
    if (!p.identifiable)
      id->setBackground(QColor(255, 215, 215));
    m_estimateTable->setItem(row, 6, id);
  }
  m_estimateTable->resizeColumnsToContents();

  m_correlationTable->clear();
  const int n = static_cast<int>(r.correlation.rows());
  m_correlationTable->setRowCount(n);
  m_correlationTable->setColumnCount(n);
  QStringList shortNames;
  for (int i = 0; i < n; ++i)
    shortNames << QStringLiteral("p%1").arg(i + 1);
  m_correlationTable->setHorizontalHeaderLabels(shortNames);
  QStringList rowNames;
  for (int i = 0; i < n; ++i)
    rowNames << QStringLiteral("p%1 %2").arg(i + 1).arg(names.value(i));
  m_correlationTable->setVerticalHeaderLabels(rowNames);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n && j < r.correlation.cols(); ++j)
    {
      const double c = r.correlation(i, j);
      auto* item = cell(num(c, 3), true);
      if (std::isfinite(c))
      {
        const int shade = static_cast<int>(255 - 120 * std::min(1.0, std::abs(c)));
        item->setBackground(c >= 0 ? QColor(shade, shade, 255) : QColor(255, shade, shade));
      }
      m_correlationTable->setItem(i, j, item);
    }
  m_correlationTable->resizeColumnsToContents();

  prepareTable(m_residualTable, { tr("Residual"), tr("Before"), tr("After") });
  const int m = static_cast<int>(r.residualsBefore.size());
  m_residualTable->setRowCount(m + 1);
  for (int i = 0; i < m; ++i)
  {
    m_residualTable->setItem(
      i,
      0,
      cell(i < int(r.targetLabels.size()) ? QString::fromStdString(r.targetLabels[i]) : QString()));
    m_residualTable->setItem(i, 1, cell(num(r.residualsBefore(i), 3), true));
    m_residualTable->setItem(
      i, 2, cell(i < r.residualsAfter.size() ? num(r.residualsAfter(i), 3) : QString(), true));
  }
  m_residualTable->setItem(m, 0, cell(tr("cost |r|²")));
  m_residualTable->setItem(m, 1, cell(num(r.costBefore, 4), true));
  m_residualTable->setItem(m, 2, cell(num(r.costAfter, 4), true));
  m_residualTable->resizeColumnsToContents();

  QStringList lines;
  lines << tr("%1 after %2 iterations; cost %3 → %4.")
             .arg(r.converged ? tr("Converged") : tr("Not converged"))
             .arg(r.iterations)
             .arg(r.costBefore, 0, 'g', 4)
             .arg(r.costAfter, 0, 'g', 4);
  for (const auto& w : r.warnings)
    lines << tr("Warning: %1").arg(QString::fromStdString(w));
  m_updateWarnings->setText(lines.join(QLatin1Char('\n')));
  m_updateWarnings->setStyleSheet(r.warnings.empty() ? QString()
                                                     : QStringLiteral("color: #8a4b00;"));
  m_apply->setEnabled(!isRunning());
}

void FaultsPanel::applyUpdate()
{
  if (!m_update || isRunning())
    return;
  if (!(m_document->rotor() == m_updateInput))
    return setPageMessage(UpdatingPage,
                          tr("The model changed after the update ran; run the update again before "
                             "applying it."),
                          true);
  QStringList names;
  for (const auto& p : m_update->parameters)
    names << QString::fromStdString(p.path);
  const auto issues = m_document->editRotor(
    m_update->updated, tr("Model updating: %1").arg(names.join(QStringLiteral(", "))));
  if (!issues.empty())
  {
    QStringList text;
    for (const auto& i : issues)
      text << QStringLiteral("%1: %2").arg(QString::fromStdString(i.jsonPath),
                                           QString::fromStdString(i.message));
    return setPageMessage(
      UpdatingPage,
      tr("The updated model is not valid; nothing was changed:\n%1").arg(text.join('\n')),
      true);
  }
  setPageMessage(UpdatingPage, tr("Applied to the model (Edit > Undo restores it)."), false);
  m_update.reset();
  m_apply->setEnabled(false);
}

// --- fault identification --------------------------------------------------------------------

void FaultsPanel::runIdentification()
{
  if (isRunning())
    return;
  setPageMessage(IdentificationPage, QString(), false);
  const QString missing = missingForMeasured(*m_document, m_logCombo->currentText());
  if (!missing.isEmpty())
    return setPageMessage(IdentificationPage, missing, true);
  std::vector<std::pair<int, EquivalentLoad>> orders;
  if (m_order1->isChecked())
    orders.emplace_back(1, EquivalentLoad::Unbalance);
  if (m_order2->isChecked())
    orders.emplace_back(2, static_cast<EquivalentLoad>(m_order2Load->currentData().toInt()));
  if (orders.empty())
    return setPageMessage(IdentificationPage, tr("Check 1x, 2x or both."), true);
  const model::Rotor rotor = m_document->rotor();
  const LoadedLog log = *m_document->findLog(m_logCombo->currentText());
  const bool mc = m_monteCarlo->isChecked();
  sim::faults::MonteCarloSearchOptions mcOptions;
  mcOptions.samplesPerNode = static_cast<std::size_t>(m_mcSamples->value());

  startJob(
    IdentificationPage,
    tr("fault identification"),
    [rotor, log, orders, mc, mcOptions](const AnalysisContext& ctx) -> std::any
    {
      IdentificationJob job;
      const MeasuredVectors v = measuredVectors(log, rotor);
      job.notes = v.notes;
      job.run.speedRpm = v.speedRpm;
      std::vector<HarmonicMeasurement> data;
      for (const auto& [order, load] : orders)
      {
        HarmonicMeasurement h;
        h.speedRpm = v.speedRpm;
        h.order = order;
        const auto& src = order == 1 ? v.oneX : v.twoX;
        h.probePhasors.resize(static_cast<Eigen::Index>(src.size()));
        for (std::size_t p = 0; p < src.size(); ++p)
          h.probePhasors(static_cast<Eigen::Index>(p)) = src[p];
        data.push_back(h);
      }
      double max1 = 0.0, max2 = 0.0;
      for (std::size_t p = 0; p < v.probes.size(); ++p)
        if (finite(v.oneX[p]))
        {
          max1 = std::max(max1, std::abs(v.oneX[p]));
          max2 = std::max(max2, std::abs(v.twoX[p]));
        }
      for (const auto& [order, load] : orders)
        if (order == 2 && max2 < 0.01 * max1)
          job.notes << QObject::tr("The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 "
                                   "µm): the 2x fit describes noise, not a fault.")
                         .arg(max2 * 1e6, 0, 'g', 2)
                         .arg(max1 * 1e6, 0, 'g', 3);
      ctx.check();
      ctx.progress(0.02);
      const sim::RotorAssembler assembler(rotor);
      const FaultForceIdentifier identifier(assembler, data);
      const double share = 1.0 / double(orders.size());
      for (std::size_t k = 0; k < orders.size(); ++k)
      {
        ctx.check();
        const auto [order, load] = orders[k];
        job.run.leastSquares.push_back(identifier.leastSquares(order, load));
        ctx.progress(share * (double(k) + (mc ? 0.1 : 1.0)));
        if (mc)
          job.run.monteCarlo.push_back(monteCarloByNode(identifier,
                                                        job.run.leastSquares.back(),
                                                        mcOptions,
                                                        ctx,
                                                        share * (double(k) + 0.1),
                                                        share * double(k + 1)));
      }
      return job;
    },
    [this](const std::any& v)
    {
      const auto& job = std::any_cast<const IdentificationJob&>(v);
      m_identification = job.run;
      setPageMessage(IdentificationPage, job.notes.join(QLatin1Char('\n')), false);
      showIdentification();
    });
}

void FaultsPanel::showIdentification()
{
  if (!m_identification)
    return;
  const FaultIdentificationRun& run = *m_identification;
  const model::Rotor& rotor = m_document->rotor();
  prepareTable(m_identificationTable,
               { tr("Order"),
                 tr("Method"),
                 tr("Load"),
                 tr("Best z [mm]"),
                 tr("At"),
                 tr("Magnitude"),
                 tr("Angle / phase [deg]"),
                 tr("Relative residual"),
                 tr("Equations / evaluations") });
  views::ResidualMapData map;
  map.title =
    tr("Residual map at %1 rpm (%2)").arg(run.speedRpm, 0, 'f', 0).arg(m_logCombo->currentText());
  for (const auto& d : rotor.disks)
    map.markers.push_back({ QString::fromStdString(d.name), d.positionM });
  for (const auto& b : rotor.bearings)
    map.markers.push_back({ QString::fromStdString(b.name), b.positionM });
  auto add = [&](const OrderIdentification& id, bool baseline)
  {
    const auto& best = id.bestFit();
    QString magnitude, angle, brief;
    describeFit(id, magnitude, angle, brief);
    const int row = m_identificationTable->rowCount();
    m_identificationTable->insertRow(row);
    m_identificationTable->setItem(row, 0, cell(QStringLiteral("%1x").arg(id.order)));
    m_identificationTable->setItem(
      row, 1, cell(baseline ? tr("Monte Carlo (thesis)") : tr("least squares")));
    m_identificationTable->setItem(row, 2, cell(loadName(id.load)));
    m_identificationTable->setItem(
      row, 3, cell(QString::number(best.positionM * 1e3, 'f', 1), true));
    m_identificationTable->setItem(row, 4, cell(elementAt(rotor, best.positionM, best.node)));
    m_identificationTable->setItem(row, 5, cell(magnitude));
    m_identificationTable->setItem(row, 6, cell(angle));
    m_identificationTable->setItem(row, 7, cell(num(best.relativeResidual, 3), true));
    m_identificationTable->setItem(
      row,
      8,
      cell(baseline ? QString::number(id.evaluations) : QString::number(id.measurementCount),
           true));
    m_identificationTable->item(row, 0)->setToolTip(QString::fromStdString(id.describeBest()));

    views::ResidualMapCurve curve;
    curve.name = baseline ? tr("%1x Monte Carlo (thesis)").arg(id.order)
                          : tr("%1x least squares (%2)").arg(id.order).arg(loadName(id.load));
    curve.origin = baseline ? views::CurveOrigin::Model : views::CurveOrigin::Measured;
    for (const auto& c : id.candidates)
    {
      curve.positionsM.push_back(c.positionM);
      curve.relativeResidual.push_back(c.relativeResidual);
    }
    map.curves.push_back(std::move(curve));
    map.best.push_back(
      { QStringLiteral("%1x%2: %3").arg(id.order).arg(baseline ? tr(" MC") : QString()).arg(brief),
        best.positionM,
        best.relativeResidual });
  };
  for (std::size_t k = 0; k < run.leastSquares.size(); ++k)
  {
    add(run.leastSquares[k], false);
    if (k < run.monteCarlo.size())
      add(run.monteCarlo[k], true);
  }
  m_identificationTable->resizeColumnsToContents();
  m_residualMap->setData(std::move(map));
}

// --- diagnosis -------------------------------------------------------------------------------

void FaultsPanel::runDiagnosis()
{
  if (isRunning())
    return;
  // Whatever was shown belonged to the run before: an error from here on must not sit beside
  // another log's findings.
  clearDiagnosis();
  setPageMessage(DiagnosisPage, QString(), false);
  const QString logName = m_logCombo->currentText();
  // The widgets' values into the twin's one options struct (twin/TwinDiagnosis.h).
  twin::TwinDiagnosisOptions options;
  options.relativeThresholdPercent = m_threshold->value();
  options.channel = m_diagnosisChannel->currentData().toString().toStdString();
  options.vectors.speedRpm = m_diagnosisSpeed->value();
  if (m_bearingGroup->isChecked())
  {
    const signal::BearingGeometry g{ m_bearingElements->value(),
                                     m_bearingElementDiameter->value(),
                                     m_bearingPitchDiameter->value(),
                                     m_bearingContactAngle->value() };
    try
    {
      signal::defectOrders(g);
    }
    catch (const std::exception& e)
    {
      return setPageMessage(DiagnosisPage,
                            tr("Bearing defects: %1 (enter the geometry from the bearing's "
                               "table, or uncheck the group).")
                              .arg(QString::fromStdString(e.what())),
                            true);
    }
    options.bearingElements = g.rollingElements;
    options.bearingElementDiameter = g.elementDiameter;
    options.bearingPitchDiameter = g.pitchDiameter;
    options.bearingContactAngleDeg = g.contactAngleDeg;
  }
  if (m_document->rotor().probes.empty() && !m_bearingGroup->isChecked())
    return setPageMessage(DiagnosisPage, missingForMeasured(*m_document, logName), true);
  const LoadedLog* found = m_document->findLog(logName);
  if (!found || !found->log)
    return setPageMessage(DiagnosisPage, missingForMeasured(*m_document, logName), true);
  const LoadedLog log = *found;
  const auto rotor = std::make_shared<const model::Rotor>(m_document->rotor());
  const twin::TwinDiagnosisInput input = twinDiagnosisInputOf(log, *rotor);
  try
  {
    // What needs no computing is refused at once, in place.
    twin::checkDiagnosisInput(input, options);
  }
  catch (const std::exception& e)
  {
    return setPageMessage(DiagnosisPage, QString::fromStdString(e.what()), true);
  }
  startJob(
    DiagnosisPage,
    tr("diagnosis"),
    [log, rotor, input, options, logName](const AnalysisContext& ctx) -> std::any
    {
      twin::JobControl control;
      control.progress = ctx.progress;
      control.check = [&ctx] { ctx.check(); };
      const twin::TwinDiagnosisResult r = twin::diagnoseAgainstTwin(input, options, control);
      DiagnosisJob job;
      job.run = diagnosisRunOf(r, logName);
      for (const auto& n : r.notes)
        job.notes << QString::fromStdString(n);
      return job;
    },
    [this](const std::any& v) { showDiagnosisJob(v); });
}

void FaultsPanel::showDiagnosisJob(const std::any& v)
{
  const auto& job = std::any_cast<const DiagnosisJob&>(v);
  // A result for a log that is no longer the chosen one is not shown under the new name.
  if (job.run.logName != m_logCombo->currentText())
    return setPageMessage(DiagnosisPage,
                          tr("The diagnosis of '%1' finished after the log was changed to '%2'; "
                             "it is not shown. Diagnose again.")
                            .arg(job.run.logName, m_logCombo->currentText()),
                          false);
  m_diagnosis = job.run;
  setPageMessage(DiagnosisPage, job.notes.join(QLatin1Char('\n')), false);
  showDiagnosis();
}

void FaultsPanel::clearDiagnosis()
{
  m_diagnosis.reset();
  for (QTableWidget* t : { m_findingsTable, m_monitorTable })
  {
    t->clear();
    t->setRowCount(0);
    t->setColumnCount(0);
  }
  m_diagnosisFor->clear();
  m_diagnosisFor->hide();
  if (!isRunning() || m_runningPage != DiagnosisPage)
    setPageMessage(DiagnosisPage, QString(), false);
}

QString FaultsPanel::diagnosisSubject() const
{
  return m_diagnosisFor->text();
}

void FaultsPanel::showDiagnosis()
{
  if (!m_diagnosis)
    return;
  const FaultDiagnosisRun& run = *m_diagnosis;
  m_diagnosisFor->setText(tr("Diagnosis of '%1' at %2 rpm (speed: %3):")
                            .arg(run.logName)
                            .arg(run.speedRpm, 0, 'f', 1)
                            .arg(run.speedSource));
  m_diagnosisFor->show();
  prepareTable(m_findingsTable,
               { tr("Finding"),
                 tr("Confidence"),
                 tr("Channel"),
                 tr("Frequency [Hz]"),
                 tr("Source"),
                 tr("Evidence") });
  m_findingsTable->setRowCount(static_cast<int>(run.findings.size()));
  for (std::size_t i = 0; i < run.findings.size(); ++i)
  {
    const auto& f = run.findings[i];
    const int row = static_cast<int>(i);
    m_findingsTable->setItem(row, 0, cell(QString::fromStdString(f.kind)));
    m_findingsTable->setItem(row, 1, cell(QString::number(f.confidence, 'f', 2), true));
    m_findingsTable->setItem(row, 2, cell(QString::fromStdString(f.channel)));
    m_findingsTable->setItem(
      row,
      3,
      cell(f.frequencyHz ? QString::number(*f.frequencyHz, 'f', 2) : QStringLiteral("-"), true));
    m_findingsTable->setItem(row, 4, cell(i < run.sources.size() ? run.sources[i] : QString()));
    auto* evidence = cell(QString::fromStdString(f.evidence));
    evidence->setToolTip(evidence->text());
    m_findingsTable->setItem(row, 5, evidence);
  }
  m_findingsTable->resizeColumnsToContents();
  m_findingsTable->horizontalHeader()->setStretchLastSection(true);
  if (run.findings.empty())
    setPageMessage(DiagnosisPage,
                   tr("No finding at %1 rpm: the log agrees with the twin within the thresholds "
                      "and no spectral rule fired.")
                       .arg(run.speedRpm, 0, 'f', 0) +
                     (pageMessage(DiagnosisPage).isEmpty()
                        ? QString()
                        : QStringLiteral("\n") + pageMessage(DiagnosisPage)),
                   false);

  prepareTable(m_monitorTable,
               { tr("Probe"),
                 tr("Order"),
                 tr("Measured [µm]"),
                 tr("Twin [µm]"),
                 tr("Residual [µm]"),
                 tr("Threshold [µm]"),
                 tr("Exceeded") });
  m_monitorTable->setRowCount(static_cast<int>(run.residuals.size()));
  for (std::size_t i = 0; i < run.residuals.size(); ++i)
  {
    const auto& r = run.residuals[i];
    const int row = static_cast<int>(i);
    m_monitorTable->setItem(row, 0, cell(QString::fromStdString(r.probe)));
    m_monitorTable->setItem(row, 1, cell(QStringLiteral("%1x").arg(r.order)));
    m_monitorTable->setItem(row, 2, cell(um(r.measuredM), true));
    m_monitorTable->setItem(row, 3, cell(um(r.twinM), true));
    m_monitorTable->setItem(row, 4, cell(um(r.residualM), true));
    m_monitorTable->setItem(row, 5, cell(um(r.thresholdM), true));
    auto* e = cell(r.exceeded ? tr("yes") : tr("no"));
    if (r.exceeded)
      e->setBackground(QColor(255, 215, 215));
    m_monitorTable->setItem(row, 6, e);
  }
  m_monitorTable->resizeColumnsToContents();
}

} // namespace rotortwin::workbench
