#include "workbench/ModalPanel.h"

#include "signal/modal/ModalResult.h"
#include "signal/modal/StabilisationDiagram.h"
#include "views/SpectrumView.h"
#include "views/TimeTraceView.h"
#include "workbench/ProjectDocument.h"

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QScatterSeries>
#include <QScrollArea>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include <cmath>

namespace rotortwin::workbench
{
namespace
{
constexpr const char* kSpectrumPrefix = "[spectrum] ";

/// The method names of twin::ModeIdentificationOptions::method, in the method combo's order
/// after "automatic".
const char* const kMethods[] = { "halfpower", "peak", "lscf", "logdec", "fit" };

QString methodLabel(signal::ModalMethod method)
{
  switch (method)
  {
    case signal::ModalMethod::Peak:
      return ModalPanel::tr("peak");
    case signal::ModalMethod::HalfPower:
      return ModalPanel::tr("peak + half power");
    case signal::ModalMethod::LogDecrement:
      return ModalPanel::tr("log decrement");
    case signal::ModalMethod::DampedSineFit:
      return ModalPanel::tr("damped sine fit");
    case signal::ModalMethod::Lscf:
      return ModalPanel::tr("LSCF stable pole");
  }
  return {};
}
} // namespace

ModalRequest modalRequestOf(const LoadedLog& log,
                            const QString& channelText,
                            double bandLowHz,
                            double bandHighHz,
                            const QString& method)
{
  ModalRequest request;
  request.log = log.log;
  const QString channel = channelText.startsWith(QLatin1String(kSpectrumPrefix))
                            ? channelText.mid(int(strlen(kSpectrumPrefix)))
                            : channelText;
  request.options.channels = { channel.toStdString() };
  request.options.bandLowHz = bandLowHz;
  request.options.bandHighHz = bandHighHz;
  request.options.method = method.toStdString();
  return request;
}

ModalPanel::ModalPanel(ProjectDocument* document, QWidget* parent)
  : QWidget(parent)
  , m_document(document)
  , m_log(new QComboBox(this))
  , m_channel(new QComboBox(this))
  , m_low(new QDoubleSpinBox(this))
  , m_high(new QDoubleSpinBox(this))
  , m_mass(new QDoubleSpinBox(this))
  , m_bearing(new QComboBox(this))
  , m_direction(new QComboBox(this))
  , m_applyDamping(new QCheckBox(tr("also damping"), this))
  , m_method(new QComboBox(this))
  , m_identify(new QPushButton(QIcon(QStringLiteral(":/icons/modal.svg")), tr("&Identify"), this))
  , m_cancel(new QPushButton(QIcon(QStringLiteral(":/icons/cancel.svg")), tr("Cancel"), this))
  , m_accept(new QPushButton(tr("&Accept into model"), this))
  , m_progress(new QProgressBar(this))
  , m_decay(new views::TimeTraceView(this))
  , m_spectrum(new views::SpectrumView(this))
  , m_stabilisation(new QChartView(this))
  , m_results(new QTableWidget(0, 5, this))
  , m_message(new QLabel(this))
{
  setObjectName(QStringLiteral("ModalPanel"));
  for (auto* s : { m_low, m_high })
  {
    s->setRange(0.0, 1e5);
    s->setDecimals(1);
    s->setSuffix(tr(" Hz"));
  }
  m_low->setValue(5.0);
  m_high->setValue(200.0);
  m_method->setObjectName(QStringLiteral("modalMethod"));
  m_method->addItem(tr("automatic (what the data supports best)"));
  m_method->addItem(tr("peak + half power"));
  m_method->addItem(tr("peak"));
  m_method->addItem(tr("LSCF"));
  m_method->addItem(tr("log decrement (a decay)"));
  m_method->addItem(tr("damped sine fit (a decay)"));
  m_cancel->setObjectName(QStringLiteral("modalCancel"));
  m_cancel->setEnabled(false);
  m_progress->setRange(0, 1000);
  m_progress->setValue(0);
  m_progress->setTextVisible(false);
  m_progress->setMaximumHeight(8);
  // The thesis used 16 kg (the rig's whole base, an equivalent value, see the digest).
  m_mass->setRange(1e-3, 1e4);
  m_mass->setDecimals(3);
  m_mass->setValue(16.0);
  m_mass->setSuffix(tr(" kg"));
  m_mass->setToolTip(tr("Mass for k = (2π fn)² m and c = 2 m ζ (2π fn); an equivalent value"));
  m_direction->addItem(QStringLiteral("x"));
  m_direction->addItem(QStringLiteral("y"));
  m_direction->setObjectName(QStringLiteral("modalDirection"));
  m_bearing->setObjectName(QStringLiteral("modalBearing"));
  m_accept->setObjectName(QStringLiteral("modalAccept"));
  // Stiffness only unless asked: the equivalent damping of a hammer test on the rig's base is
  // rarely the bearing's own (the thesis kept its bearing damping from elsewhere).
  m_applyDamping->setObjectName(QStringLiteral("modalApplyDamping"));
  m_applyDamping->setChecked(false);
  m_applyDamping->setToolTip(tr("Checked: the bearing's damping c = 2 m ζ ωn is set too; "
                                "unchecked: only its stiffness k = m ωn²"));
  m_results->setHorizontalHeaderLabels(
    { tr("Method"), tr("fn [Hz]"), tr("ζ"), tr("k [N/m]"), tr("c [N s/m]") });
  m_results->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_results->verticalHeader()->hide();
  m_results->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_results->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_message->setWordWrap(true);
  m_stabilisation->setMinimumHeight(120);
  m_decay->setMinimumHeight(120);
  m_spectrum->setMinimumHeight(120);

  auto* form = new QFormLayout;
  form->addRow(tr("Hammer test log:"), m_log);
  form->addRow(tr("Channel:"), m_channel);
  auto* band = new QHBoxLayout;
  band->addWidget(m_low);
  band->addWidget(new QLabel(QStringLiteral("–"), this));
  band->addWidget(m_high);
  form->addRow(tr("Band:"), band);
  form->addRow(tr("Method:"), m_method);
  form->addRow(tr("Mass:"), m_mass);
  auto* target = new QHBoxLayout;
  target->addWidget(m_bearing, 1);
  target->addWidget(m_direction);
  target->addWidget(m_applyDamping);
  form->addRow(tr("Into bearing:"), target);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_identify);
  buttons->addWidget(m_cancel);
  buttons->addWidget(m_accept);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(m_decay);
  split->addWidget(m_spectrum);
  split->addWidget(m_stabilisation);
  split->addWidget(m_results);
  // The charts get the height; the results table keeps a few rows (it scrolls).
  split->setStretchFactor(0, 2);
  split->setStretchFactor(1, 3);
  split->setStretchFactor(2, 2);
  split->setStretchFactor(3, 1);
  // The three charts, the form and the table want about 700 px: in a scroll area, so that the
  // panel does not set the window's minimum height above a 1280 x 800 screen.
  auto* content = new QWidget(this);
  auto* layout = new QVBoxLayout(content);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(m_progress);
  layout->addWidget(m_message);
  layout->addWidget(split, 1);
  auto* scroll = new QScrollArea(this);
  scroll->setObjectName(QStringLiteral("modalScroll"));
  scroll->setWidget(content);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  auto* outer = new QVBoxLayout(this);
  outer->setContentsMargins(0, 0, 0, 0);
  outer->addWidget(scroll);

  connect(m_document, &ProjectDocument::logsChanged, this, &ModalPanel::refreshLogs);
  connect(m_document,
          &ProjectDocument::rotorChanged,
          this,
          [this]
          {
            const QString current = m_bearing->currentText();
            m_bearing->clear();
            m_bearing->addItem(tr("(project only)"));
            for (const auto& b : m_document->rotor().bearings)
              m_bearing->addItem(QString::fromStdString(b.name));
            const int i = m_bearing->findText(current);
            m_bearing->setCurrentIndex(i < 0 ? 0 : i);
          });
  connect(m_log, &QComboBox::currentTextChanged, this, &ModalPanel::refreshChannels);
  connect(m_identify, &QPushButton::clicked, this, &ModalPanel::identify);
  connect(m_cancel, &QPushButton::clicked, this, &ModalPanel::cancelIdentification);
  connect(&m_job, &JobRunner::progress, m_progress, &QProgressBar::setValue);
  connect(&m_job,
          &JobRunner::cancelled,
          this,
          [this]
          {
            setRunning(false);
            m_message->setText(tr("Identification cancelled; nothing was changed."));
            Q_EMIT identificationEnded();
          });
  connect(m_accept, &QPushButton::clicked, this, &ModalPanel::acceptSelected);
  connect(m_mass, &QDoubleSpinBox::valueChanged, this, &ModalPanel::updateEquivalents);
  refreshLogs();
}

void ModalPanel::refreshLogs()
{
  const QString current = m_log->currentText();
  m_log->clear();
  for (const auto& l : m_document->logs())
    m_log->addItem(l.reference.name);
  const int i = m_log->findText(current);
  if (i >= 0)
    m_log->setCurrentIndex(i);
  refreshChannels();
}

void ModalPanel::refreshChannels()
{
  m_channel->clear();
  const LoadedLog* log = m_document->findLog(m_log->currentText());
  if (!log)
    return;
  for (const auto& c : log->log->channels)
    m_channel->addItem(QString::fromStdString(c.name));
  for (const auto& s : log->log->spectra)
    m_channel->addItem(QLatin1String(kSpectrumPrefix) + QString::fromStdString(s.name));
}

bool ModalPanel::identify()
{
  const LoadedLog* log = m_document->findLog(m_log->currentText());
  if (!log)
  {
    m_message->setText(tr("Import a hammer-test log first."));
    return false;
  }
  const QString channelText = m_channel->currentText();
  if (channelText.isEmpty())
  {
    m_message->setText(tr("This log has no channel to identify."));
    return false;
  }
  const int methodIndex = m_method->currentIndex();
  const QString method =
    methodIndex > 0 ? QString::fromLatin1(kMethods[methodIndex - 1]) : QString();
  ModalRequest request = modalRequestOf(*log, channelText, m_low->value(), m_high->value(), method);
  const QString logName = m_log->currentText();
  setRunning(true);
  m_message->setText(tr("Identifying %1 ...").arg(channelText));
  m_job.start<twin::ModeIdentificationResult>(
    [request = std::move(request)](const JobContext& context)
    {
      twin::JobControl control;
      control.progress = [&context](double f) { context.setProgress(f); };
      control.check = [&context] { context.throwIfCancelled(); };
      return twin::identifyModes(
        std::vector<const io::RigLog*>{ request.log.get() }, request.options, control);
    },
    [this, channelText, logName](twin::ModeIdentificationResult result)
    {
      setRunning(false);
      m_resultLog = logName;
      m_resultChannel = channelText;
      showResult(result, channelText);
      Q_EMIT identificationEnded();
    },
    [this](const QString& error)
    {
      setRunning(false);
      m_peaks.clear();
      m_results->setRowCount(0);
      m_message->setText(tr("Identification failed: %1").arg(error));
      Q_EMIT identificationEnded();
    });
  return true;
}

void ModalPanel::cancelIdentification()
{
  m_job.cancel();
}

bool ModalPanel::isIdentifying() const
{
  return m_job.isRunning();
}

void ModalPanel::setRunning(bool running)
{
  m_identify->setEnabled(!running);
  m_cancel->setEnabled(running);
  m_progress->setValue(0);
}

void ModalPanel::showResult(const twin::ModeIdentificationResult& result,
                            const QString& channelText)
{
  m_peaks.clear();
  m_results->setRowCount(0);
  const bool spectrum = channelText.startsWith(QLatin1String(kSpectrumPrefix));
  const QString label = methodLabel(result.method);
  if (!result.rows.empty())
    for (const auto& row : result.rows.front())
      m_peaks.push_back({ row.frequencyHz, row.dampingRatio, label });
  const QString unit = result.test.channels.empty()
                         ? QString()
                         : QString::fromStdString(result.test.channels.front().unit);

  // The decay (time channels), read from the log the results are of.
  m_decay->setVisible(!spectrum);
  if (!spectrum)
  {
    views::TimeTraceData decay;
    decay.quantity = tr("Decay");
    const LoadedLog* log = m_document->findLog(m_resultLog);
    if (const io::Channel* c = log ? log->log->find(channelText.toStdString()) : nullptr)
      decay.channels.push_back({ QString::fromStdString(c->name),
                                 unit,
                                 c->sampleRateHz,
                                 c->startOffsetS,
                                 c->samples,
                                 views::CurveOrigin::Measured });
    m_decay->setData(std::move(decay));
  }
  else
    m_decay->setData({});

  // What the identification looked at, with its modes labelled.
  views::SpectrumData sd;
  sd.unit = unit;
  sd.peakLabelCount = static_cast<int>(m_peaks.size());
  const twin::ChannelView* view = result.views.empty() ? nullptr : &result.views.front();
  if (view)
  {
    views::SpectrumCurve curve;
    curve.name = channelText;
    curve.frequencyHz = view->frequencyHz;
    curve.amplitude = view->magnitude;
    sd.curves.push_back(std::move(curve));
  }
  m_spectrum->setData(std::move(sd));

  // The LSCF stabilisation diagram, when the method made one.
  auto* chart = new QChart;
  if (view && view->diagram)
  {
    chart->setTitle(tr("Stabilisation diagram (LSCF)"));
    auto* stable = new QScatterSeries;
    stable->setName(tr("stable"));
    stable->setColor(QColor(30, 140, 60));
    stable->setMarkerSize(7);
    auto* other = new QScatterSeries;
    other->setName(tr("not stable"));
    other->setColor(QColor(170, 170, 170));
    other->setMarkerSize(5);
    std::size_t maxOrder = 0;
    for (const auto& order : view->diagram->orders)
    {
      maxOrder = std::max(maxOrder, order.order);
      for (const auto& p : order.poles)
        (p.stable() ? stable : other)->append(p.pole.frequencyHz(), double(order.order));
    }
    chart->addSeries(other);
    chart->addSeries(stable);
    auto* x = new QValueAxis;
    const double low = view->frequencyHz.empty() ? m_low->value() : view->frequencyHz.front();
    const double high = view->frequencyHz.empty() ? m_high->value() : view->frequencyHz.back();
    x->setRange(low, high);
    x->setTitleText(tr("Frequency [Hz]"));
    auto* y = new QValueAxis;
    y->setRange(0, double(maxOrder + 2));
    y->setTitleText(tr("Model order"));
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (auto* s : { stable, other })
    {
      s->attachAxis(x);
      s->attachAxis(y);
    }
  }
  else
    chart->setTitle(result.input == twin::HammerInput::MagnitudeSpectrum
                      ? tr("Stabilisation diagram: needs complex data (a decay or an FRF); this "
                           "spectrum is magnitude only")
                      : tr("Stabilisation diagram: choose the method LSCF"));
  QChart* old = m_stabilisation->chart();
  m_stabilisation->setChart(chart);
  delete old;

  m_message->setText(
    m_peaks.empty()
      ? tr("No mode found in the band.")
      : tr("%n result(s); select one and accept it.", nullptr, static_cast<int>(m_peaks.size())));
  updateEquivalents();
  if (!m_peaks.empty())
    m_results->selectRow(0);
}

void ModalPanel::updateEquivalents()
{
  m_results->setRowCount(static_cast<int>(m_peaks.size()));
  for (int r = 0; r < m_results->rowCount(); ++r)
  {
    const auto& p = m_peaks[static_cast<std::size_t>(r)];
    QString k = QStringLiteral("–"), c = QStringLiteral("–");
    QString why; // why k and c are not given (shown on the row)
    try
    {
      const auto e = signal::equivalentSdof(
        p.frequencyHz, std::isnan(p.dampingRatio) ? 0.0 : p.dampingRatio, m_mass->value());
      k = QString::number(e.stiffnessNPerM, 'g', 5);
      if (!std::isnan(p.dampingRatio))
        c = QString::number(e.dampingNsPerM, 'g', 4);
    }
    catch (const std::exception& e)
    {
      why = tr("No equivalent stiffness and damping: %1").arg(QString::fromStdString(e.what()));
    }
    const QStringList cells = { p.method,
                                QString::number(p.frequencyHz, 'f', 3),
                                std::isnan(p.dampingRatio)
                                  ? QStringLiteral("–")
                                  : QString::number(p.dampingRatio, 'f', 4),
                                k,
                                c };
    for (int col = 0; col < cells.size(); ++col)
    {
      auto* item = new QTableWidgetItem(cells[col]);
      if (!why.isEmpty() && col >= 3)
        item->setToolTip(why);
      m_results->setItem(r, col, item);
    }
  }
}

bool ModalPanel::acceptSelected()
{
  const int row = m_results->currentRow();
  if (row < 0 || row >= static_cast<int>(m_peaks.size()))
  {
    m_message->setText(tr("Select a result to accept."));
    return false;
  }
  const auto& p = m_peaks[static_cast<std::size_t>(row)];
  const double zeta = std::isnan(p.dampingRatio) ? 0.0 : p.dampingRatio;
  signal::EquivalentSdof e;
  try
  {
    e = signal::equivalentSdof(p.frequencyHz, zeta, m_mass->value());
  }
  catch (const std::exception& ex)
  {
    m_message->setText(QString::fromStdString(ex.what()));
    return false;
  }
  IdentifiedMode mode;
  mode.logName = m_resultLog;
  mode.channelName = m_resultChannel;
  mode.naturalFrequencyHz = p.frequencyHz;
  mode.dampingRatio = zeta;
  mode.massKg = m_mass->value();
  mode.stiffnessNPerM = e.stiffnessNPerM;
  mode.dampingNsPerM = e.dampingNsPerM;
  m_document->addMode(mode);
  const int bearing = m_bearing->currentIndex() - 1;
  QString applied;
  if (bearing >= 0 && bearing < static_cast<int>(m_document->rotor().bearings.size()))
  {
    model::Rotor edited = m_document->rotor();
    auto& b = edited.bearings[static_cast<std::size_t>(bearing)];
    if (b.coefficients.empty())
      b.coefficients.emplace_back();
    const bool x = m_direction->currentIndex() == 0;
    const QString kName = x ? QStringLiteral("kxx") : QStringLiteral("kyy");
    const QString cName = x ? QStringLiteral("cxx") : QStringLiteral("cyy");
    // Damping only when asked for and identified; the history text names exactly what is set.
    const bool setDamping = m_applyDamping->isChecked() && !std::isnan(p.dampingRatio);
    for (auto& c : b.coefficients)
    {
      (x ? c.kxxNPerM : c.kyyNPerM) = e.stiffnessNPerM;
      if (setDamping)
        (x ? c.cxxNsPerM : c.cyyNsPerM) = e.dampingNsPerM;
    }
    const QString bearingName = QString::fromStdString(b.name);
    const QString text = setDamping ? tr("Identified %1 = %2 N/m and %3 = %4 N s/m into %5")
                                        .arg(kName)
                                        .arg(e.stiffnessNPerM, 0, 'g', 5)
                                        .arg(cName)
                                        .arg(e.dampingNsPerM, 0, 'g', 4)
                                        .arg(bearingName)
                                    : tr("Identified %1 = %2 N/m into %3")
                                        .arg(kName)
                                        .arg(e.stiffnessNPerM, 0, 'g', 5)
                                        .arg(bearingName);
    const auto issues = m_document->editRotor(edited, text);
    if (!issues.empty())
    {
      m_message->setText(tr("Rejected: %1").arg(QString::fromStdString(issues.front().message)));
      return false;
    }
    applied = QStringLiteral(" ") + text + QLatin1Char('.');
    if (m_applyDamping->isChecked() && !setDamping)
      applied += tr(" This result has no damping ratio: the damping was left as it was.");
    else if (!setDamping)
      applied += tr(" The damping was left as it was.");
  }
  m_message->setText(tr("Accepted fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.")
                       .arg(p.frequencyHz, 0, 'f', 3)
                       .arg(zeta, 0, 'f', 4)
                       .arg(e.stiffnessNPerM, 0, 'g', 5)
                       .arg(m_mass->value()) +
                     applied);
  return true;
}

QString ModalPanel::messageText() const
{
  return m_message->text();
}

} // namespace rotortwin::workbench
