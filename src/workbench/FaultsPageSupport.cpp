#include "workbench/FaultsPageSupport.h"

#include "core/Conventions.h"
#include "sim/ParameterPath.h"
#include "twin/NxVectors.h"
#include "workbench/MeasurementSummary.h"

#include <QComboBox>
#include <QObject>
#include <QTableWidget>

#include <cmath>
#include <stdexcept>

namespace rotortwin::workbench
{

QString FaultsPageContext::logName() const
{
  return logCombo ? logCombo->currentText() : QString();
}

PageMessage::PageMessage(QWidget* parent)
  : QLabel(parent)
{
  setObjectName(QStringLiteral("pageMessage"));
  setWordWrap(true);
  setTextInteractionFlags(Qt::TextSelectableByMouse);
  hide();
}

void PageMessage::say(const QString& text, bool error)
{
  setText(text);
  setStyleSheet(error ? QStringLiteral("color: #b00020; font-weight: bold;")
                      : QStringLiteral("color: #404040;"));
  setProperty("error", error);
  setVisible(!text.isEmpty());
}

namespace faults
{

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

std::vector<PathChoice> parameterChoices(const model::Rotor& rotor)
{
  std::vector<PathChoice> out;
  auto add = [&](const QString& path, const QString& what)
  {
    try
    {
      const sim::ParameterPath p(path.toStdString(), rotor);
      out.push_back(
        { path,
          QStringLiteral("%1  (%2 = %3)").arg(path, what).arg(p.value(rotor), 0, 'g', 5),
          QString() });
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

QString num(double v, int digits)
{
  return std::isfinite(v) ? QString::number(v, 'g', digits) : QStringLiteral("-");
}

QTableWidgetItem* cell(const QString& text, bool numeric)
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

} // namespace faults

} // namespace rotortwin::workbench
