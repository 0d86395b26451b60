#include "workbench/ModalPanel.h"

#include "signal/modal/FrfEstimator.h"
#include "signal/modal/HalfPowerBandwidth.h"
#include "signal/modal/LogDecrement.h"
#include "signal/modal/Lscf.h"
#include "signal/modal/ModalResult.h"
#include "signal/modal/PeakPicking.h"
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
  , m_identify(new QPushButton(QIcon(QStringLiteral(":/icons/modal.svg")), tr("&Identify"), this))
  , m_accept(new QPushButton(tr("&Accept into model"), this))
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
  form->addRow(tr("Mass:"), m_mass);
  auto* target = new QHBoxLayout;
  target->addWidget(m_bearing, 1);
  target->addWidget(m_direction);
  target->addWidget(m_applyDamping);
  form->addRow(tr("Into bearing:"), target);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_identify);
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
  m_peaks.clear();
  m_results->setRowCount(0);
  const LoadedLog* log = m_document->findLog(m_log->currentText());
  if (!log)
  {
    m_message->setText(tr("Import a hammer-test log first."));
    return false;
  }
  const QString channelText = m_channel->currentText();
  const double low = m_low->value(), high = m_high->value();
  std::vector<double> f;
  std::vector<std::complex<double>> h;
  bool complexData = true;
  QString unit;
  try
  {
    if (channelText.startsWith(QLatin1String(kSpectrumPrefix)))
    {
      const auto* s =
        log->log->findSpectrum(channelText.mid(int(strlen(kSpectrumPrefix))).toStdString());
      if (!s)
        throw std::invalid_argument("spectrum not found");
      f = s->frequencyHz;
      complexData = !s->magnitudeOnly;
      unit = QString::fromStdString(s->unit);
      for (const auto& v : s->values)
        h.push_back(s->decibel ? std::complex<double>(std::pow(10.0, v.real() / 20.0), 0.0) : v);
      m_decay->setData({});
    }
    else
    {
      const auto* c = log->log->find(channelText.toStdString());
      if (!c)
        throw std::invalid_argument("channel not found");
      unit = QString::fromStdString(c->unit);
      const auto est = signal::decaySpectrum(c->samples, c->sampleRateHz);
      f = est.frequencyHz;
      h = est.h1;
      views::TimeTraceData decay;
      decay.quantity = tr("Decay");
      decay.channels.push_back({ QString::fromStdString(c->name),
                                 unit,
                                 c->sampleRateHz,
                                 c->startOffsetS,
                                 c->samples,
                                 views::CurveOrigin::Measured });
      m_decay->setData(std::move(decay));
    }
    std::vector<double> magnitude;
    for (const auto& v : h)
      magnitude.push_back(std::abs(v));
    signal::PeakPickingOptions po;
    po.minFrequencyHz = low;
    po.maxFrequencyHz = high;
    po.maxPeaks = 5;
    const auto picked = signal::pickPeaks(f, magnitude, po);
    views::SpectrumData sd;
    sd.unit = unit;
    sd.peakLabelCount = static_cast<int>(picked.size());
    views::SpectrumCurve curve;
    curve.name = channelText;
    for (std::size_t k = 0; k < f.size(); ++k)
      if (f[k] >= low && f[k] <= high)
      {
        curve.frequencyHz.push_back(f[k]);
        curve.amplitude.push_back(magnitude[k]);
      }
    sd.curves.push_back(std::move(curve));
    m_spectrum->setData(std::move(sd));
    for (const auto& p : picked)
    {
      const auto hp = signal::halfPowerBandwidth(f, magnitude, p.index);
      m_peaks.push_back({ hp ? hp->frequencyHz : p.frequencyHz,
                          hp ? hp->dampingRatio : std::nan(""),
                          tr("peak + half power") });
    }
    // Logarithmic decrement of the decay, band-limited around the strongest peak.
    if (!channelText.startsWith(QLatin1String(kSpectrumPrefix)) && !picked.empty())
    {
      const auto strongest =
        *std::max_element(picked.begin(),
                          picked.end(),
                          [](const auto& a, const auto& b) { return a.magnitude < b.magnitude; });
      signal::LogDecrementOptions lo;
      lo.bandLowHz = strongest.frequencyHz * 0.7;
      lo.bandHighHz = strongest.frequencyHz * 1.3;
      const auto* c = log->log->find(channelText.toStdString());
      if (const auto ld = signal::logDecrement(c->samples, c->sampleRateHz, lo))
        m_peaks.push_back({ ld->frequencyHz, ld->dampingRatio, tr("log decrement") });
    }
    // LSCF stabilisation diagram on complex data.
    auto* chart = new QChart;
    chart->setTitle(tr("Stabilisation diagram (LSCF)"));
    if (complexData)
    {
      const std::size_t maxOrder = 24;
      signal::LscfEstimator lscf(f, { h }, low, high, maxOrder);
      const auto diagram = signal::buildStabilisationDiagram(lscf, 4, 2);
      auto* stable = new QScatterSeries;
      stable->setName(tr("stable"));
      stable->setColor(QColor(30, 140, 60));
      stable->setMarkerSize(7);
      auto* other = new QScatterSeries;
      other->setName(tr("not stable"));
      other->setColor(QColor(170, 170, 170));
      other->setMarkerSize(5);
      for (const auto& order : diagram.orders)
        for (const auto& p : order.poles)
          (p.stable() ? stable : other)->append(p.pole.frequencyHz(), double(order.order));
      chart->addSeries(other);
      chart->addSeries(stable);
      auto* x = new QValueAxis;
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
      chart->setTitle(tr("Stabilisation diagram (LSCF)"));
      for (const auto& pole : signal::selectStablePoles(diagram))
        m_peaks.push_back({ pole.frequencyHz(), pole.dampingRatio(), tr("LSCF stable pole") });
    }
    if (!complexData)
      chart->setTitle(tr("Stabilisation diagram: needs complex data (a decay or an FRF); this "
                         "spectrum is magnitude only"));
    m_decay->setVisible(!channelText.startsWith(QLatin1String(kSpectrumPrefix)));
    QChart* old = m_stabilisation->chart();
    m_stabilisation->setChart(chart);
    delete old;
  }
  catch (const std::exception& e)
  {
    m_message->setText(tr("Identification failed: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  m_message->setText(
    m_peaks.empty()
      ? tr("No peak found in the band.")
      : tr("%n result(s); select one and accept it.", nullptr, static_cast<int>(m_peaks.size())));
  updateEquivalents();
  if (!m_peaks.empty())
    m_results->selectRow(0);
  return !m_peaks.empty();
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
  mode.logName = m_log->currentText();
  mode.channelName = m_channel->currentText();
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
