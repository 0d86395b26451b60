#include "workbench/BalancingPanel.h"

#include "workbench/ProjectDocument.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <cmath>

namespace rotortwin::workbench
{

namespace
{
namespace sb = sim::balancing;

QString num(double v, int decimals)
{
  return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
}

double lagDeg(std::complex<double> v)
{
  double a = -std::arg(v) * 180.0 / M_PI;
  return a < 0.0 ? a + 360.0 : a;
}

/// "35.63 ± 0.21", or the value alone when no repeats gave a deviation.
QString withStd(double value, double std, int decimals)
{
  return std::isfinite(std)
           ? QStringLiteral("%1 \u00b1 %2").arg(num(value, decimals), num(std, decimals))
           : num(value, decimals);
}

QTableWidgetItem* cell(const QString& text)
{
  auto* item = new QTableWidgetItem(text);
  item->setFlags(item->flags() & ~Qt::ItemIsEditable);
  return item;
}

QDoubleSpinBox* spin(double lo, double hi, double value, int decimals, const QString& suffix)
{
  auto* s = new QDoubleSpinBox;
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setValue(value);
  s->setSuffix(suffix);
  return s;
}
} // namespace

BalancingPanel::BalancingPanel(ProjectDocument* document, QWidget* parent)
  : QWidget(parent)
  , m_document(document)
{
  setObjectName(QStringLiteral("balancingPanel"));
  setWindowTitle(tr("Balancing"));
  auto* top = new QVBoxLayout(this);

  auto* methodRow = new QHBoxLayout;
  methodRow->addWidget(new QLabel(tr("Method:")));
  m_method = new QComboBox;
  m_method->setObjectName(QStringLiteral("balancingMethod"));
  m_method->addItem(tr("Trial runs (influence coefficients)"), QStringLiteral("icm"));
  m_method->addItem(tr("Twin alone (no trial run)"), QStringLiteral("model"));
  m_method->addItem(tr("Twin and trial runs (hybrid)"), QStringLiteral("hybrid"));
  m_method->addItem(tr("Calibration shipped with the model"), QStringLiteral("calibration"));
  methodRow->addWidget(m_method, 1);
  top->addLayout(methodRow);

  // The steps at the rig.
  auto* steps = new QGroupBox(tr("Steps at the rig"));
  auto* grid = new QGridLayout(steps);
  const QString stepNames[4] = { tr("1. Reference run"),
                                 tr("2. Trial weight on plane 1"),
                                 tr("3. Trial weight on plane 2"),
                                 tr("4. State to balance (empty: the reference run)") };
  grid->addWidget(new QLabel(tr("Vector file")), 0, 1);
  grid->addWidget(new QLabel(tr("Run name starts with")), 0, 3);
  grid->addWidget(new QLabel(tr("Trial mass")), 0, 4);
  grid->addWidget(new QLabel(tr("Radius")), 0, 5);
  grid->addWidget(new QLabel(tr("Angle (hole scale)")), 0, 6);
  for (int s = 0; s < 4; ++s)
  {
    grid->addWidget(new QLabel(stepNames[s]), s + 1, 0);
    m_path[s] = new QLineEdit;
    m_path[s]->setObjectName(QStringLiteral("balancingPath%1").arg(s));
    m_path[s]->setPlaceholderText(tr("vector table (CSV)"));
    grid->addWidget(m_path[s], s + 1, 1);
    m_browse[s] = new QPushButton(tr("Browse..."));
    grid->addWidget(m_browse[s], s + 1, 2);
    connect(m_browse[s], &QPushButton::clicked, this, [this, s] { browse(s); });
    m_run[s] = new QLineEdit;
    m_run[s]->setObjectName(QStringLiteral("balancingRun%1").arg(s));
    m_run[s]->setPlaceholderText(tr("all rows"));
    m_run[s]->setMaximumWidth(140);
    grid->addWidget(m_run[s], s + 1, 3);
  }
  for (int t = 0; t < 2; ++t)
  {
    m_trialMass[t] = spin(0.0, 1000.0, 0.8, 2, tr(" g"));
    m_trialMass[t]->setObjectName(QStringLiteral("trialMass%1").arg(t));
    m_trialRadius[t] = spin(1.0, 1000.0, 30.0, 1, tr(" mm"));
    m_trialAngle[t] = spin(-360.0, 360.0, 0.0, 1, tr(" deg"));
    m_trialAngle[t]->setObjectName(QStringLiteral("trialAngle%1").arg(t));
    m_trialRemoved[t] = new QCheckBox(tr("removed, not added"));
    m_trialLeftOn[t] = new QCheckBox(tr("left on"));
    m_trialLeftOn[t]->setToolTip(tr("The trial weight stays on the rotor for the next runs and "
                                    "the correction"));
    grid->addWidget(m_trialMass[t], t + 2, 4);
    grid->addWidget(m_trialRadius[t], t + 2, 5);
    grid->addWidget(m_trialAngle[t], t + 2, 6);
    grid->addWidget(m_trialRemoved[t], t + 2, 7);
    grid->addWidget(m_trialLeftOn[t], t + 2, 8);
  }
  grid->setColumnStretch(1, 1);
  top->addWidget(steps);

  auto* middle = new QHBoxLayout;
  // Planes and the rig frame.
  auto* frameBox = new QGroupBox(tr("Planes and angles"));
  auto* form = new QFormLayout(frameBox);
  for (int p = 0; p < 2; ++p)
  {
    m_plane[p] = new QComboBox;
    form->addRow(p == 0 ? tr("Plane 1 (disk):") : tr("Plane 2 (disk):"), m_plane[p]);
  }
  m_singlePlane = new QCheckBox(tr("Single plane (plane 1 only)"));
  form->addRow(m_singlePlane);
  m_sense = new QComboBox;
  m_sense->addItem(tr("against the rotation"), 1);
  m_sense->addItem(tr("with the rotation"), 0);
  form->addRow(tr("Hole scale counts:"), m_sense);
  m_offset = spin(-360.0, 360.0, 0.0, 1, tr(" deg"));
  m_offset->setToolTip(tr("Where the keyphasor sees the hole scale's 0 deg mark, in the model's "
                          "frame (from +x towards +y at the keyphasor pulse)"));
  form->addRow(tr("Keyphasor offset:"), m_offset);
  m_fitFrame = new QCheckBox(tr("Fit sense and offset from the trial runs"));
  m_fitFrame->setChecked(true);
  form->addRow(m_fitFrame);
  middle->addWidget(frameBox);

  // Probes and speeds.
  auto* chanBox = new QGroupBox(tr("Probes and speeds used"));
  auto* chanLayout = new QVBoxLayout(chanBox);
  m_channels = new QTableWidget(0, 4);
  m_channels->setObjectName(QStringLiteral("balancingChannels"));
  m_channels->setHorizontalHeaderLabels(
    { tr("Probe"), tr("Speed (rpm)"), tr("Use"), tr("Weight") });
  m_channels->horizontalHeader()->setStretchLastSection(true);
  m_channels->verticalHeader()->hide();
  m_channels->verticalHeader()->setDefaultSectionSize(22);
  m_channels->setMaximumHeight(200);
  chanLayout->addWidget(m_channels);
  chanLayout->addWidget(new QLabel(tr("Filled from the state's vectors after a run.")));
  middle->addWidget(chanBox, 1);

  // The user's screws and the disk's holes.
  auto* screwBox = new QGroupBox(tr("Screws and holes"));
  auto* screwLayout = new QVBoxLayout(screwBox);
  m_screws = new QTableWidget(0, 1);
  m_screws->setObjectName(QStringLiteral("balancingScrews"));
  m_screws->setHorizontalHeaderLabels({ tr("Screw mass (g)") });
  m_screws->horizontalHeader()->setStretchLastSection(true);
  m_screws->verticalHeader()->hide();
  m_screws->verticalHeader()->setDefaultSectionSize(22);
  m_screws->setMaximumHeight(200);
  for (double m : sb::defaultScrewMassesKg())
  {
    const int r = m_screws->rowCount();
    m_screws->insertRow(r);
    m_screws->setItem(r, 0, new QTableWidgetItem(QString::number(m * 1e3)));
  }
  screwLayout->addWidget(m_screws);
  auto* screwButtons = new QHBoxLayout;
  m_addScrew = new QPushButton(tr("Add"));
  m_removeScrew = new QPushButton(tr("Remove"));
  screwButtons->addWidget(m_addScrew);
  screwButtons->addWidget(m_removeScrew);
  screwLayout->addLayout(screwButtons);
  connect(m_addScrew,
          &QPushButton::clicked,
          this,
          [this]
          {
            const int r = m_screws->rowCount();
            m_screws->insertRow(r);
            m_screws->setItem(r, 0, new QTableWidgetItem(QStringLiteral("1")));
            m_screws->setCurrentCell(r, 0);
          });
  connect(m_removeScrew,
          &QPushButton::clicked,
          this,
          [this]
          {
            if (m_screws->currentRow() >= 0)
              m_screws->removeRow(m_screws->currentRow());
          });
  auto* holeForm = new QFormLayout;
  m_holeCount = new QSpinBox;
  m_holeCount->setRange(1, 64);
  m_holeCount->setValue(16);
  holeForm->addRow(tr("Holes per disk:"), m_holeCount);
  m_holeRadius = spin(1.0, 1000.0, 30.0, 1, tr(" mm"));
  holeForm->addRow(tr("Hole radius:"), m_holeRadius);
  m_maxHoles = new QSpinBox;
  m_maxHoles->setRange(1, 3);
  m_maxHoles->setValue(2);
  holeForm->addRow(tr("Holes per plane at most:"), m_maxHoles);
  screwLayout->addLayout(holeForm);
  middle->addWidget(screwBox);
  top->addLayout(middle);

  auto* buttons = new QHBoxLayout;
  m_compute = new QPushButton(tr("Compute correction"));
  m_compute->setObjectName(QStringLiteral("balancingCompute"));
  m_cancel = new QPushButton(tr("Cancel"));
  m_cancel->setEnabled(false);
  m_message = new QLabel;
  m_message->setWordWrap(true);
  m_message->setObjectName(QStringLiteral("balancingMessage"));
  buttons->addWidget(m_compute);
  buttons->addWidget(m_cancel);
  buttons->addWidget(m_message, 1);
  top->addLayout(buttons);
  connect(m_compute, &QPushButton::clicked, this, [this] { compute(); });
  connect(m_cancel, &QPushButton::clicked, this, &BalancingPanel::cancel);

  // Results.
  auto* results = new QHBoxLayout;
  m_planes = new QTableWidget(0, 6);
  m_planes->setObjectName(QStringLiteral("balancingPlanes"));
  m_planes->setHorizontalHeaderLabels({ tr("Plane"),
                                        tr("Unbalance (g mm)"),
                                        tr("Angle (deg)"),
                                        tr("Correction"),
                                        tr("Screws (hole: mass)"),
                                        tr("Residual (g mm)") });
  m_planes->horizontalHeader()->setStretchLastSection(true);
  m_planes->verticalHeader()->hide();
  m_planes->setMinimumHeight(110);
  m_planes->resizeColumnsToContents();
  results->addWidget(m_planes, 3);
  m_predicted = new QTableWidget(0, 4);
  m_predicted->setObjectName(QStringLiteral("balancingPredicted"));
  m_predicted->setHorizontalHeaderLabels(
    { tr("Probe"), tr("Speed (rpm)"), tr("1X now (um @ lag deg)"), tr("1X after (um @ lag deg)") });
  m_predicted->horizontalHeader()->setStretchLastSection(true);
  m_predicted->verticalHeader()->hide();
  m_predicted->setMinimumHeight(230);
  m_predicted->resizeColumnsToContents();
  m_predicted->verticalHeader()->setDefaultSectionSize(22);
  results->addWidget(m_predicted, 2);
  top->addLayout(results, 1);
  m_grade = new QLabel;
  m_grade->setObjectName(QStringLiteral("balancingGrade"));
  m_grade->setWordWrap(true);
  top->addWidget(m_grade);
  m_bookkeeping = new QLabel;
  m_bookkeeping->setObjectName(QStringLiteral("balancingBookkeeping"));
  m_bookkeeping->setWordWrap(true);
  m_bookkeeping->setTextInteractionFlags(Qt::TextSelectableByMouse);
  top->addWidget(m_bookkeeping);

  connect(
    &m_watcher, &QFutureWatcher<BalancingJobOutcome>::finished, this, &BalancingPanel::jobDone);
  connect(m_method, &QComboBox::currentIndexChanged, this, [this] { updateStepStates(); });
  connect(m_singlePlane, &QCheckBox::toggled, this, [this] { updateStepStates(); });
  if (m_document)
  {
    connect(m_document, &ProjectDocument::rotorChanged, this, &BalancingPanel::refreshPlanes);
    connect(m_document,
            &ProjectDocument::balancingChanged,
            this,
            [this] { restoreSession(m_document->project().balancing); });
  }
  refreshPlanes();
  updateStepStates();
}

BalancingPanel::~BalancingPanel()
{
  if (m_cancelFlag)
    m_cancelFlag->store(true);
  m_watcher.waitForFinished();
}

void BalancingPanel::refreshPlanes()
{
  QStringList disks;
  if (m_document)
    for (const auto& d : m_document->project().rotor.disks)
      disks << QString::fromStdString(d.name);
  for (int p = 0; p < 2; ++p)
  {
    const QString keep = m_plane[p]->currentText();
    m_plane[p]->clear();
    m_plane[p]->addItems(disks);
    const int i = disks.indexOf(keep);
    m_plane[p]->setCurrentIndex(i >= 0 ? i : std::min(p, static_cast<int>(disks.size()) - 1));
  }
}

void BalancingPanel::updateStepStates()
{
  const QString method = m_method->currentData().toString();
  const bool trials = method == QLatin1String("icm") || method == QLatin1String("hybrid");
  for (int s = 1; s <= 2; ++s)
  {
    const bool on = (trials || m_fitFrame->isChecked()) && !(s == 2 && m_singlePlane->isChecked());
    m_path[s]->setEnabled(on);
    m_run[s]->setEnabled(on);
    m_browse[s]->setEnabled(on);
    m_trialMass[s - 1]->setEnabled(on);
    m_trialRadius[s - 1]->setEnabled(on);
    m_trialAngle[s - 1]->setEnabled(on);
    m_trialRemoved[s - 1]->setEnabled(on);
    m_trialLeftOn[s - 1]->setEnabled(on);
  }
  m_plane[1]->setEnabled(!m_singlePlane->isChecked());
}

void BalancingPanel::browse(int step)
{
  const QString path = QFileDialog::getOpenFileName(
    this, tr("Open a vector table"), QString(), tr("Vector tables (*.csv *.txt);;All files (*)"));
  if (!path.isEmpty())
    m_path[step]->setText(path);
}

BalancingJobInput BalancingPanel::gatherInput(QString* problem) const
{
  BalancingJobInput in;
  if (m_document)
  {
    in.rotor = m_document->project().rotor;
    in.modelPath = m_document->project().modelSourcePath;
  }
  in.method = m_method->currentData().toString();
  BalancingStep* steps[4] = { &in.reference, &in.trialOne, &in.trialTwo, &in.state };
  for (int s = 0; s < 4; ++s)
    *steps[s] = { m_path[s]->text(), m_run[s]->text() };
  const bool single = m_singlePlane->isChecked();
  in.planes << m_plane[0]->currentText();
  if (!single)
    in.planes << m_plane[1]->currentText();
  if (!single && in.planes[0] == in.planes[1])
    *problem = tr("Plane 1 and plane 2 are the same disk.");
  const int trialCount = single ? 1 : 2;
  for (int t = 0; t < trialCount; ++t)
  {
    sb::TrialWeight w;
    w.plane = static_cast<std::size_t>(t);
    w.massKg = m_trialMass[t]->value() * 1e-3;
    w.radiusM = m_trialRadius[t]->value() * 1e-3;
    w.angleDeg = m_trialAngle[t]->value();
    w.action = m_trialRemoved[t]->isChecked() ? sb::TrialAction::Removed : sb::TrialAction::Added;
    w.leftOn = m_trialLeftOn[t]->isChecked();
    const bool needed = in.method == QLatin1String("icm") || in.method == QLatin1String("hybrid");
    if (needed && w.massKg <= 0.0)
      *problem = tr("Trial %1: the trial mass must be above 0 g.").arg(t + 1);
    in.trials.push_back(w);
  }
  in.frame.sense =
    m_sense->currentData().toInt() ? sb::AngleSense::AgainstRotation : sb::AngleSense::WithRotation;
  in.frame.keyphasorOffsetDeg = m_offset->value();
  in.fitFrame = m_fitFrame->isChecked() && in.method != QLatin1String("calibration");
  for (int r = 0; r < m_channels->rowCount(); ++r)
  {
    const QString probe = m_channels->item(r, 0)->text();
    const int speed = m_channels->item(r, 1)->text().toInt();
    const bool use = m_channels->item(r, 2)->checkState() == Qt::Checked;
    bool ok = false;
    const double weight = m_channels->item(r, 3)->text().toDouble(&ok);
    if (!ok || weight < 0.0 || !std::isfinite(weight))
      *problem = tr("Probes and speeds, row %1: the weight '%2' is not a number of 0 or more.")
                   .arg(r + 1)
                   .arg(m_channels->item(r, 3)->text());
    in.channelChoice[{ probe, speed }] = { use, weight };
  }
  for (int r = 0; r < m_screws->rowCount(); ++r)
  {
    const auto* item = m_screws->item(r, 0);
    const QString text = item ? item->text().trimmed() : QString();
    if (text.isEmpty())
      continue;
    bool ok = false;
    const double g = text.toDouble(&ok);
    if (!ok || !(g > 0.0) || !std::isfinite(g))
    {
      *problem = tr("Screw masses, row %1: '%2' is not a mass above 0 g.").arg(r + 1).arg(text);
      continue;
    }
    in.screwMassesKg.push_back(g * 1e-3);
  }
  if (in.screwMassesKg.empty() && problem->isEmpty())
    *problem = tr("Screw masses: enter at least one screw mass.");
  in.holes.holeCount = m_holeCount->value();
  in.holes.radiusM = m_holeRadius->value() * 1e-3;
  in.maxHolesPerPlane = m_maxHoles->value();
  return in;
}

bool BalancingPanel::compute()
{
  if (m_watcher.isRunning())
  {
    m_message->setText(tr("A computation is running."));
    return false;
  }
  QString problem;
  const BalancingJobInput input = gatherInput(&problem);
  if (!problem.isEmpty())
  {
    m_message->setText(problem);
    return false;
  }
  m_cancelFlag = std::make_shared<std::atomic<bool>>(false);
  auto flag = m_cancelFlag;
  m_compute->setEnabled(false);
  m_cancel->setEnabled(true);
  m_message->setText(tr("Computing..."));
  m_watcher.setFuture(
    QtConcurrent::run([input, flag] { return runBalancingJob(input, flag.get()); }));
  return true;
}

void BalancingPanel::cancel()
{
  if (m_cancelFlag)
    m_cancelFlag->store(true);
}

void BalancingPanel::jobDone()
{
  m_compute->setEnabled(true);
  m_cancel->setEnabled(false);
  const BalancingJobOutcome outcome = m_watcher.result();
  if (outcome.cancelled)
    m_message->setText(tr("Cancelled; nothing changed."));
  else if (!outcome.error.isEmpty())
    m_message->setText(outcome.error);
  else
  {
    m_outcome = std::make_unique<BalancingJobOutcome>(outcome);
    // The frame used (fitted or from the calibration) shows where the user sets it.
    m_sense->setCurrentIndex(outcome.frame.sense == sb::AngleSense::AgainstRotation ? 0 : 1);
    m_offset->setValue(outcome.frame.keyphasorOffsetDeg);
    showOutcome(outcome);
    m_message->setText(tr("Done: %1 probe vectors, condition number %2.")
                         .arg(outcome.channels.size())
                         .arg(num(outcome.plan.estimate.conditionNumber, 1)));
    if (m_document)
      m_document->setBalancing(sessionJson());
  }
  Q_EMIT finished();
}

void BalancingPanel::showOutcome(const BalancingJobOutcome& o)
{
  const auto& plan = o.plan;
  QJsonArray planes;
  m_planes->setRowCount(static_cast<int>(plan.corrections.size()));
  for (std::size_t d = 0; d < plan.corrections.size(); ++d)
  {
    const auto& e = plan.estimate.planes[d];
    const auto& c = plan.corrections[d];
    QStringList screws;
    QJsonArray holes;
    for (const auto& s : c.split.screws)
    {
      screws
        << tr("%1: %2 g at %3 deg").arg(s.hole).arg(num(s.massKg * 1e3, 2), num(s.angleDeg, 1));
      holes.append(QJsonObject{ { QStringLiteral("hole"), s.hole },
                                { QStringLiteral("angle_deg"), s.angleDeg },
                                { QStringLiteral("mass_g"), s.massKg * 1e3 } });
    }
    const int r = static_cast<int>(d);
    m_planes->setItem(r, 0, cell(QString::fromStdString(e.plane)));
    m_planes->setItem(r, 1, cell(withStd(e.magnitudeGmm(), e.stdMagnitudeKgM * 1e6, 2)));
    m_planes->setItem(r, 2, cell(withStd(e.angleDeg(), e.stdAngleDeg, 1)));
    m_planes->setItem(r,
                      3,
                      cell(tr("%1 g mm at %2 deg")
                             .arg(num(std::abs(c.correctionKgM) * 1e6, 2),
                                  num(sb::angleDegOf(c.correctionKgM), 1))));
    m_planes->setItem(
      r, 4, cell(screws.isEmpty() ? tr("nothing to mount") : screws.join(QStringLiteral("; "))));
    m_planes->setItem(r, 5, cell(num(c.split.residualKgM * 1e6, 2)));
    planes.append(QJsonObject{
      { QStringLiteral("name"), QString::fromStdString(e.plane) },
      { QStringLiteral("unbalance_g_mm"), e.magnitudeGmm() },
      { QStringLiteral("unbalance_angle_deg"), e.angleDeg() },
      { QStringLiteral("unbalance_g_mm_std"),
        std::isfinite(e.stdMagnitudeKgM) ? QJsonValue(e.stdMagnitudeKgM * 1e6) : QJsonValue() },
      { QStringLiteral("unbalance_angle_deg_std"),
        std::isfinite(e.stdAngleDeg) ? QJsonValue(e.stdAngleDeg) : QJsonValue() },
      { QStringLiteral("correction_g_mm"), std::abs(c.correctionKgM) * 1e6 },
      { QStringLiteral("correction_angle_deg"), sb::angleDegOf(c.correctionKgM) },
      { QStringLiteral("holes"), holes },
      { QStringLiteral("residual_g_mm"), c.split.residualKgM * 1e6 } });
  }
  m_planes->resizeColumnsToContents();

  QJsonArray predicted;
  m_predicted->setRowCount(static_cast<int>(plan.predictions.size()));
  for (std::size_t i = 0; i < plan.predictions.size(); ++i)
  {
    const auto& p = plan.predictions[i];
    const int r = static_cast<int>(i);
    m_predicted->setItem(r, 0, cell(QString::fromStdString(p.channel.probe)));
    m_predicted->setItem(r, 1, cell(num(p.channel.speedRpm, 0)));
    m_predicted->setItem(
      r, 2, cell(tr("%1 @ %2").arg(num(std::abs(p.beforeM) * 1e6, 3), num(lagDeg(p.beforeM), 1))));
    m_predicted->setItem(
      r, 3, cell(tr("%1 @ %2").arg(num(std::abs(p.afterM) * 1e6, 3), num(lagDeg(p.afterM), 1))));
    predicted.append(
      QJsonObject{ { QStringLiteral("probe"), QString::fromStdString(p.channel.probe) },
                   { QStringLiteral("speed_rpm"), p.channel.speedRpm },
                   { QStringLiteral("before_um"), std::abs(p.beforeM) * 1e6 },
                   { QStringLiteral("before_lag_deg"), lagDeg(p.beforeM) },
                   { QStringLiteral("after_um"), std::abs(p.afterM) * 1e6 },
                   { QStringLiteral("after_lag_deg"), lagDeg(p.afterM) } });
  }
  m_predicted->resizeColumnsToContents();

  // The channel table keeps the user's choices for channels it had.
  std::map<std::pair<QString, int>, std::pair<bool, QString>> old;
  for (int r = 0; r < m_channels->rowCount(); ++r)
    old[{ m_channels->item(r, 0)->text(), m_channels->item(r, 1)->text().toInt() }] = {
      m_channels->item(r, 2)->checkState() == Qt::Checked, m_channels->item(r, 3)->text()
    };
  m_channels->setRowCount(static_cast<int>(o.channels.size()));
  for (std::size_t i = 0; i < o.channels.size(); ++i)
  {
    const int r = static_cast<int>(i);
    const QString probe = QString::fromStdString(o.channels[i].probe);
    const int speed = static_cast<int>(std::lround(o.channels[i].speedRpm));
    const auto it = old.find({ probe, speed });
    m_channels->setItem(r, 0, cell(probe));
    m_channels->setItem(r, 1, cell(QString::number(speed)));
    auto* use = cell(QString());
    use->setFlags(use->flags() | Qt::ItemIsUserCheckable);
    use->setCheckState(it == old.end() || it->second.first ? Qt::Checked : Qt::Unchecked);
    m_channels->setItem(r, 2, use);
    m_channels->setItem(
      r, 3, new QTableWidgetItem(it == old.end() ? QStringLiteral("1") : it->second.second));
  }

  QString grade;
  if (plan.gradeKnown)
    grade = tr("ISO 21940-11 at %1 rpm, rotor %2 kg: G %3 before (grade G %4), G %5 after the "
               "correction (grade G %6). The standard is for rotors with rigid behaviour: here an "
               "indication of the residual unbalance.")
              .arg(num(plan.serviceSpeedRpm, 0), num(o.rotorMassKg, 2))
              .arg(QString::number(plan.gradeBefore.equivalentMmPerS, 'g', 3))
              .arg(plan.gradeBefore.gradeMmPerS)
              .arg(QString::number(plan.gradeAfter.equivalentMmPerS, 'g', 3))
              .arg(plan.gradeAfter.gradeMmPerS);
  m_grade->setText(grade);
  m_bookkeeping->setText(tr("Bookkeeping: ") + o.bookkeeping.join(QLatin1Char(' ')));

  m_resultJson = QJsonObject{
    { QStringLiteral("method"), o.methodUsed },
    { QStringLiteral("frame"),
      QJsonObject{
        { QStringLiteral("angle_sense"), QString::fromStdString(sb::toString(o.frame.sense)) },
        { QStringLiteral("keyphasor_offset_deg"), o.frame.keyphasorOffsetDeg },
        { QStringLiteral("source"), o.frameSource } } },
    { QStringLiteral("planes"), planes },
    { QStringLiteral("predicted"), predicted },
    { QStringLiteral("grade_text"), grade },
    { QStringLiteral("bookkeeping"), QJsonArray::fromStringList(o.bookkeeping) },
  };
}

QJsonObject BalancingPanel::sessionJson() const
{
  QJsonArray steps, trials, screws, channels;
  for (int s = 0; s < 4; ++s)
    steps.append(QJsonObject{ { QStringLiteral("path"), m_path[s]->text() },
                              { QStringLiteral("run"), m_run[s]->text() } });
  for (int t = 0; t < 2; ++t)
    trials.append(QJsonObject{ { QStringLiteral("mass_g"), m_trialMass[t]->value() },
                               { QStringLiteral("radius_mm"), m_trialRadius[t]->value() },
                               { QStringLiteral("angle_deg"), m_trialAngle[t]->value() },
                               { QStringLiteral("removed"), m_trialRemoved[t]->isChecked() },
                               { QStringLiteral("left_on"), m_trialLeftOn[t]->isChecked() } });
  for (int r = 0; r < m_screws->rowCount(); ++r)
    if (m_screws->item(r, 0))
      screws.append(m_screws->item(r, 0)->text());
  for (int r = 0; r < m_channels->rowCount(); ++r)
    channels.append(
      QJsonObject{ { QStringLiteral("probe"), m_channels->item(r, 0)->text() },
                   { QStringLiteral("speed_rpm"), m_channels->item(r, 1)->text().toInt() },
                   { QStringLiteral("use"), m_channels->item(r, 2)->checkState() == Qt::Checked },
                   { QStringLiteral("weight"), m_channels->item(r, 3)->text() } });
  QJsonObject j{ { QStringLiteral("method"), m_method->currentData().toString() },
                 { QStringLiteral("steps"), steps },
                 { QStringLiteral("trials"), trials },
                 { QStringLiteral("planes"),
                   QJsonArray{ m_plane[0]->currentText(), m_plane[1]->currentText() } },
                 { QStringLiteral("single_plane"), m_singlePlane->isChecked() },
                 { QStringLiteral("angle_sense"),
                   m_sense->currentData().toInt() ? QStringLiteral("against rotation")
                                                  : QStringLiteral("with rotation") },
                 { QStringLiteral("keyphasor_offset_deg"), m_offset->value() },
                 { QStringLiteral("fit_frame"), m_fitFrame->isChecked() },
                 { QStringLiteral("screws_g"), screws },
                 { QStringLiteral("hole_count"), m_holeCount->value() },
                 { QStringLiteral("hole_radius_mm"), m_holeRadius->value() },
                 { QStringLiteral("max_holes"), m_maxHoles->value() },
                 { QStringLiteral("channels"), channels } };
  if (!m_resultJson.isEmpty())
    j[QStringLiteral("result")] = m_resultJson;
  return j;
}

void BalancingPanel::restoreSession(const QJsonObject& j)
{
  if (j.isEmpty() || j == sessionJson())
    return;
  const int m = m_method->findData(j.value(QStringLiteral("method")).toString());
  if (m >= 0)
    m_method->setCurrentIndex(m);
  const QJsonArray steps = j.value(QStringLiteral("steps")).toArray();
  for (int s = 0; s < 4 && s < steps.size(); ++s)
  {
    m_path[s]->setText(steps[s].toObject().value(QStringLiteral("path")).toString());
    m_run[s]->setText(steps[s].toObject().value(QStringLiteral("run")).toString());
  }
  const QJsonArray trials = j.value(QStringLiteral("trials")).toArray();
  for (int t = 0; t < 2 && t < trials.size(); ++t)
  {
    const QJsonObject o = trials[t].toObject();
    m_trialMass[t]->setValue(o.value(QStringLiteral("mass_g")).toDouble(m_trialMass[t]->value()));
    m_trialRadius[t]->setValue(
      o.value(QStringLiteral("radius_mm")).toDouble(m_trialRadius[t]->value()));
    m_trialAngle[t]->setValue(o.value(QStringLiteral("angle_deg")).toDouble());
    m_trialRemoved[t]->setChecked(o.value(QStringLiteral("removed")).toBool());
    m_trialLeftOn[t]->setChecked(o.value(QStringLiteral("left_on")).toBool());
  }
  const QJsonArray planes = j.value(QStringLiteral("planes")).toArray();
  for (int p = 0; p < 2 && p < planes.size(); ++p)
  {
    const int i = m_plane[p]->findText(planes[p].toString());
    if (i >= 0)
      m_plane[p]->setCurrentIndex(i);
  }
  m_singlePlane->setChecked(j.value(QStringLiteral("single_plane")).toBool());
  m_sense->setCurrentIndex(
    j.value(QStringLiteral("angle_sense")).toString() == QLatin1String("with rotation") ? 1 : 0);
  m_offset->setValue(j.value(QStringLiteral("keyphasor_offset_deg")).toDouble());
  m_fitFrame->setChecked(j.value(QStringLiteral("fit_frame")).toBool(true));
  const QJsonArray screws = j.value(QStringLiteral("screws_g")).toArray();
  if (!screws.isEmpty())
  {
    m_screws->setRowCount(0);
    for (const auto& s : screws)
    {
      const int r = m_screws->rowCount();
      m_screws->insertRow(r);
      m_screws->setItem(r, 0, new QTableWidgetItem(s.toString()));
    }
  }
  m_holeCount->setValue(j.value(QStringLiteral("hole_count")).toInt(16));
  m_holeRadius->setValue(j.value(QStringLiteral("hole_radius_mm")).toDouble(30.0));
  m_maxHoles->setValue(j.value(QStringLiteral("max_holes")).toInt(2));
  const QJsonArray channels = j.value(QStringLiteral("channels")).toArray();
  m_channels->setRowCount(static_cast<int>(channels.size()));
  for (int r = 0; r < channels.size(); ++r)
  {
    const QJsonObject o = channels[r].toObject();
    m_channels->setItem(r, 0, cell(o.value(QStringLiteral("probe")).toString()));
    m_channels->setItem(r, 1, cell(QString::number(o.value(QStringLiteral("speed_rpm")).toInt())));
    auto* use = cell(QString());
    use->setFlags(use->flags() | Qt::ItemIsUserCheckable);
    use->setCheckState(o.value(QStringLiteral("use")).toBool(true) ? Qt::Checked : Qt::Unchecked);
    m_channels->setItem(r, 2, use);
    m_channels->setItem(
      r, 3, new QTableWidgetItem(o.value(QStringLiteral("weight")).toString(QStringLiteral("1"))));
  }
  m_resultJson = j.value(QStringLiteral("result")).toObject();
  m_grade->setText(m_resultJson.value(QStringLiteral("grade_text")).toString());
  QStringList book;
  for (const auto& b : m_resultJson.value(QStringLiteral("bookkeeping")).toArray())
    book << b.toString();
  m_bookkeeping->setText(book.isEmpty() ? QString()
                                        : tr("Bookkeeping: ") + book.join(QLatin1Char(' ')));
  m_planes->setRowCount(0);
  m_predicted->setRowCount(0);
  const QJsonArray rp = m_resultJson.value(QStringLiteral("planes")).toArray();
  m_planes->setRowCount(static_cast<int>(rp.size()));
  for (int r = 0; r < rp.size(); ++r)
  {
    const QJsonObject o = rp[r].toObject();
    QStringList screwsText;
    for (const auto& h : o.value(QStringLiteral("holes")).toArray())
      screwsText << tr("%1: %2 g at %3 deg")
                      .arg(h.toObject().value(QStringLiteral("hole")).toInt())
                      .arg(num(h.toObject().value(QStringLiteral("mass_g")).toDouble(), 2),
                           num(h.toObject().value(QStringLiteral("angle_deg")).toDouble(), 1));
    m_planes->setItem(r, 0, cell(o.value(QStringLiteral("name")).toString()));
    const auto stdOf = [&](const char* key)
    {
      const QJsonValue v = o.value(QLatin1String(key));
      return v.isDouble() ? v.toDouble() : std::nan("");
    };
    m_planes->setItem(r,
                      1,
                      cell(withStd(o.value(QStringLiteral("unbalance_g_mm")).toDouble(),
                                   stdOf("unbalance_g_mm_std"),
                                   2)));
    m_planes->setItem(r,
                      2,
                      cell(withStd(o.value(QStringLiteral("unbalance_angle_deg")).toDouble(),
                                   stdOf("unbalance_angle_deg_std"),
                                   1)));
    m_planes->setItem(
      r,
      3,
      cell(tr("%1 g mm at %2 deg")
             .arg(num(o.value(QStringLiteral("correction_g_mm")).toDouble(), 2),
                  num(o.value(QStringLiteral("correction_angle_deg")).toDouble(), 1))));
    m_planes->setItem(
      r,
      4,
      cell(screwsText.isEmpty() ? tr("nothing to mount") : screwsText.join(QStringLiteral("; "))));
    m_planes->setItem(r, 5, cell(num(o.value(QStringLiteral("residual_g_mm")).toDouble(), 2)));
  }
  const QJsonArray pr = m_resultJson.value(QStringLiteral("predicted")).toArray();
  m_predicted->setRowCount(static_cast<int>(pr.size()));
  for (int r = 0; r < pr.size(); ++r)
  {
    const QJsonObject o = pr[r].toObject();
    m_predicted->setItem(r, 0, cell(o.value(QStringLiteral("probe")).toString()));
    m_predicted->setItem(r, 1, cell(num(o.value(QStringLiteral("speed_rpm")).toDouble(), 0)));
    m_predicted->setItem(
      r,
      2,
      cell(tr("%1 @ %2").arg(num(o.value(QStringLiteral("before_um")).toDouble(), 3),
                             num(o.value(QStringLiteral("before_lag_deg")).toDouble(), 1))));
    m_predicted->setItem(
      r,
      3,
      cell(tr("%1 @ %2").arg(num(o.value(QStringLiteral("after_um")).toDouble(), 3),
                             num(o.value(QStringLiteral("after_lag_deg")).toDouble(), 1))));
  }
  updateStepStates();
}

QString balancingReportHtml(const QJsonObject& session)
{
  const QJsonObject r = session.value(QStringLiteral("result")).toObject();
  if (r.isEmpty())
    return {};
  const auto esc = [](const QString& s) { return s.toHtmlEscaped(); };
  QString h = BalancingPanel::tr("<h2>Balancing</h2>");
  h +=
    BalancingPanel::tr(
      "<p>Method: %1. Frame: hole scale counted %2, keyphasor offset %3 deg (%4).</p>")
      .arg(
        esc(r.value(QStringLiteral("method")).toString()),
        esc(r.value(QStringLiteral("frame"))
              .toObject()
              .value(QStringLiteral("angle_sense"))
              .toString()),
        num(r.value(QStringLiteral("frame"))
              .toObject()
              .value(QStringLiteral("keyphasor_offset_deg"))
              .toDouble(),
            1),
        esc(
          r.value(QStringLiteral("frame")).toObject().value(QStringLiteral("source")).toString()));
  h += QStringLiteral(
         "<table border=\"1\" cellspacing=\"0\" "
         "cellpadding=\"3\"><tr><th>%1</th><th>%2</th><th>%3</th><th>%4</th><th>%5</th></tr>")
         .arg(BalancingPanel::tr("Plane"),
              BalancingPanel::tr("Unbalance (g mm @ deg)"),
              BalancingPanel::tr("Correction (g mm @ deg)"),
              BalancingPanel::tr("Screws (hole: mass)"),
              BalancingPanel::tr("Residual (g mm)"));
  for (const auto& pv : r.value(QStringLiteral("planes")).toArray())
  {
    const QJsonObject p = pv.toObject();
    QStringList screws;
    for (const auto& hv : p.value(QStringLiteral("holes")).toArray())
      screws << QStringLiteral("%1: %2 g @ %3")
                  .arg(hv.toObject().value(QStringLiteral("hole")).toInt())
                  .arg(num(hv.toObject().value(QStringLiteral("mass_g")).toDouble(), 2),
                       num(hv.toObject().value(QStringLiteral("angle_deg")).toDouble(), 1));
    const auto val = [&](const char* key)
    {
      const QJsonValue v = p.value(QLatin1String(key));
      return v.isDouble() ? v.toDouble() : std::nan("");
    };
    h +=
      QStringLiteral("<tr><td>%1</td><td>%2 @ %3</td><td>%4 @ %5</td><td>%6</td><td>%7</td></tr>")
        .arg(esc(p.value(QStringLiteral("name")).toString()),
             withStd(val("unbalance_g_mm"), val("unbalance_g_mm_std"), 2),
             withStd(val("unbalance_angle_deg"), val("unbalance_angle_deg_std"), 1),
             num(val("correction_g_mm"), 2),
             num(val("correction_angle_deg"), 1),
             esc(screws.join(QStringLiteral("; "))),
             num(val("residual_g_mm"), 2));
  }
  h += QStringLiteral("</table>");
  h += QStringLiteral("<table border=\"1\" cellspacing=\"0\" "
                      "cellpadding=\"3\"><tr><th>%1</th><th>%2</th><th>%3</th><th>%4</th></tr>")
         .arg(BalancingPanel::tr("Probe"),
              BalancingPanel::tr("Speed (rpm)"),
              BalancingPanel::tr("1X now (um @ lag deg)"),
              BalancingPanel::tr("1X after (um @ lag deg)"));
  for (const auto& pv : r.value(QStringLiteral("predicted")).toArray())
  {
    const QJsonObject p = pv.toObject();
    h += QStringLiteral("<tr><td>%1</td><td>%2</td><td>%3 @ %4</td><td>%5 @ %6</td></tr>")
           .arg(esc(p.value(QStringLiteral("probe")).toString()),
                num(p.value(QStringLiteral("speed_rpm")).toDouble(), 0),
                num(p.value(QStringLiteral("before_um")).toDouble(), 3),
                num(p.value(QStringLiteral("before_lag_deg")).toDouble(), 1),
                num(p.value(QStringLiteral("after_um")).toDouble(), 3),
                num(p.value(QStringLiteral("after_lag_deg")).toDouble(), 1));
  }
  h += QStringLiteral("</table>");
  h += QStringLiteral("<p>%1</p>").arg(esc(r.value(QStringLiteral("grade_text")).toString()));
  QStringList book;
  for (const auto& b : r.value(QStringLiteral("bookkeeping")).toArray())
    book << esc(b.toString());
  h += QStringLiteral("<p>%1</p>").arg(book.join(QStringLiteral("<br>")));
  return h;
}

} // namespace rotortwin::workbench
