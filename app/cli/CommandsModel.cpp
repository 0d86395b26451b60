/// `validate MODEL [--json]`: read and check a *.rotor.json file and summarise the rotor.
#include "CommandOutput.h"
#include "CommandRegistry.h"

#include "model/Mesh.h"
#include "model/ModelFile.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <sstream>

namespace rotortwin::cli
{

namespace
{
using model::Rotor;

nlohmann::ordered_json issuesJson(const std::vector<model::ModelIssue>& issues)
{
  auto out = nlohmann::ordered_json::array();
  for (const auto& i : issues)
    out.push_back({ { "path", i.jsonPath }, { "message", i.message } });
  return out;
}

void printSummary(std::ostream& out,
                  const std::string& path,
                  const Rotor& r,
                  const model::Mesh& mesh)
{
  const double shaftMass = model::shaftMassKg(r);
  const double diskMass = model::diskMassKg(r);
  out << path << ": valid\n"
      << "  name            " << r.name << "\n"
      << "  shaft           " << fmt("%.4f", r.shaftLengthM()) << " m in " << r.sections.size()
      << " section(s), " << fmt("%.4f", shaftMass) << " kg\n"
      << "  disks           " << r.disks.size() << ", " << fmt("%.4f", diskMass) << " kg\n"
      << "  rotating mass   " << fmt("%.4f", shaftMass + diskMass) << " kg\n"
      << "  mesh            " << mesh.nodeCount() << " nodes, " << mesh.elements.size()
      << " elements (max element length " << fmt("%.4g", r.maxElementLengthM) << " m)\n";
  for (const auto& d : r.disks)
    out << "  disk            " << d.name << " at " << fmt("%.4f", d.positionM)
        << " m: " << fmt("%.4f", d.massKg) << " kg, Ip " << fmt("%.4g", d.polarInertiaKgM2)
        << ", Id " << fmt("%.4g", d.diametralInertiaKgM2) << " kg m2"
        << (d.geometry ? " (from geometry)" : "") << "\n";
  for (const auto& b : r.bearings)
  {
    const auto c = b.at(b.speedsRpm.empty() ? 0.0 : b.speedsRpm.front());
    out << "  bearing         " << b.name << " at " << fmt("%.4f", b.positionM) << " m: kxx "
        << fmt("%.4g", c.kxxNPerM) << ", kyy " << fmt("%.4g", c.kyyNPerM) << " N/m, cxx "
        << fmt("%.4g", c.cxxNsPerM) << ", cyy " << fmt("%.4g", c.cyyNsPerM) << " N s/m";
    if (!b.speedsRpm.empty())
      out << " at " << fmt("%g", b.speedsRpm.front()) << " rpm (table of " << b.speedsRpm.size()
          << " speeds to " << fmt("%g", b.speedsRpm.back()) << " rpm)";
    out << "\n";
  }
  for (const auto& p : r.probes)
    out << "  probe           " << p.name << " at " << fmt("%.4f", p.positionM) << " m, "
        << fmt("%g", p.angleDeg) << " deg\n";
  for (const auto& u : r.unbalances)
    out << "  unbalance       " << u.name << " at " << fmt("%.4f", u.positionM)
        << " m: " << fmt("%.4g", u.magnitudeKgM) << " kg m at " << fmt("%g", u.phaseDeg)
        << " deg\n";
  if (r.drive)
    out << "  drive           motor " << fmt("%.4g", r.drive->motorInertiaKgM2)
        << " kg m2, coupling " << fmt("%.4g", r.drive->couplingInertiaKgM2) << " kg m2, "
        << fmt("%.4g", r.drive->couplingStiffnessNmPerRad) << " N m/rad at "
        << fmt("%.4f", r.drive->couplingPositionM) << " m\n";
  out << "  notes           " << r.notes.size() << "\n";
}

nlohmann::ordered_json summaryJson(const std::string& path, const Rotor& r, const model::Mesh& mesh)
{
  const double shaftMass = model::shaftMassKg(r);
  const double diskMass = model::diskMassKg(r);
  nlohmann::ordered_json out;
  out["valid"] = true;
  out["file"] = path;
  out["issues"] = nlohmann::ordered_json::array();
  out["name"] = r.name;
  out["shaft_length_m"] = r.shaftLengthM();
  out["shaft_mass_kg"] = shaftMass;
  out["disk_mass_kg"] = diskMass;
  out["mass_kg"] = shaftMass + diskMass;
  out["max_element_length_m"] = r.maxElementLengthM;
  out["node_count"] = mesh.nodeCount();
  out["element_count"] = mesh.elements.size();
  out["sections"] = r.sections.size();
  auto disks = nlohmann::ordered_json::array();
  for (const auto& d : r.disks)
    disks.push_back({ { "name", d.name },
                      { "position_m", d.positionM },
                      { "mass_kg", d.massKg },
                      { "polar_inertia_kg_m2", d.polarInertiaKgM2 },
                      { "diametral_inertia_kg_m2", d.diametralInertiaKgM2 } });
  out["disks"] = disks;
  auto bearings = nlohmann::ordered_json::array();
  for (const auto& b : r.bearings)
    bearings.push_back(
      { { "name", b.name }, { "position_m", b.positionM }, { "tabulated", !b.speedsRpm.empty() } });
  out["bearings"] = bearings;
  auto probes = nlohmann::ordered_json::array();
  for (const auto& p : r.probes)
    probes.push_back(
      { { "name", p.name }, { "position_m", p.positionM }, { "angle_deg", p.angleDeg } });
  out["probes"] = probes;
  out["unbalances"] = r.unbalances.size();
  out["drive"] = r.drive.has_value();
  out["notes"] = r.notes.size();
  return out;
}

int runValidate(const Args& args)
{
  const std::string& path = args.positional(0, "MODEL");
  if (args.positionals().size() > 1)
    throw UsageError("validate takes one MODEL");
  const bool json = args.flag("json");
  try
  {
    const Rotor rotor = model::readModelFile(path);
    const model::Mesh mesh = model::buildMesh(rotor);
    if (json)
      std::cout << summaryJson(path, rotor, mesh)
                     .dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
                << "\n";
    else
      printSummary(std::cout, path, rotor, mesh);
    return 0;
  }
  catch (const model::ModelError& e)
  {
    std::cerr << e.what() << "\n";
    if (json)
    {
      nlohmann::ordered_json out;
      out["valid"] = false;
      out["file"] = path;
      out["issues"] = issuesJson(e.issues());
      printJson(out);
    }
    else
      std::cerr << path << ": invalid (" << e.issues().size() << " issue"
                << (e.issues().size() == 1 ? "" : "s") << ")\n";
    return 1;
  }
}

const CommandRegistrar kValidate{
  { "validate",
    "read and check a *.rotor.json model; print its summary or every issue (exit 1 if invalid)",
    [](CommandLine& line)
    {
      line.positional("MODEL", "the rotor model to check (*.rotor.json)");
      line.json();
    },
    &runValidate }
};

} // namespace

} // namespace rotortwin::cli
