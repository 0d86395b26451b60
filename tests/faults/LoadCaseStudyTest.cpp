/// Load-case study (thesis LC1..LC5), Monte Carlo envelopes and shard merging.
#include "TestSupport.h"

#include "model/ModelFile.h"
#include "sim/HarmonicLoad.h"
#include "sim/HarmonicResponse.h"
#include "sim/IncrementalAssembly.h"
#include "sim/ParameterPath.h"
#include "sim/ResponseSystem.h"
#include "sim/RotorAssembler.h"
#include "sim/UnbalanceResponse.h"
#include "sim/faults/LoadCaseStudy.h"
#include "sim/faults/MonteCarloStudy.h"

using namespace rotortwin;
using namespace rotortwin::sim;
using namespace rotortwin::sim::faults;

namespace
{
model::Rotor thesisRotor()
{
  return model::readModelFile(test::modelPath("rk4-thesis.rotor.json"));
}

SweepConfig thesisConfig(const model::Rotor& rotor)
{
  return { 1200.0, thesisLoadCases(rotor), thesisIncrements() };
}
} // namespace

class LoadCaseStudyTest : public QObject
{
  Q_OBJECT
private Q_SLOTS:
  void baselineMatchesHarmonicResponseSolver()
  {
    // The baseline item must equal the response engineer's full-system harmonic solve of the
    // same model (independent code path); tolerance 1e-9 relative (round-off only).
    const model::Rotor rotor = thesisRotor();
    LoadCaseStudy study(rotor, thesisConfig(rotor));
    QCOMPARE(study.itemCount(), std::size_t(31));
    const SweepItem base = study.runItem(0);
    RotorAssembler assembler(rotor);
    const auto forcing = assembleForcing(unbalanceLoads(rotor),
                                         static_cast<Eigen::Index>(assembler.layout().size()),
                                         [&](double z, Dof d) { return assembler.dofAt(z, d); });
    HarmonicResponseSolver solver(
      ResponseSystem::fromAssembler(assembler), forcing, probeRows(assembler, nullptr));
    const Eigen::VectorXcd r = solver.outputsAt(1200.0 * 3.14159265358979323846 / 30.0, 1);
    for (Eigen::Index p = 0; p < r.size(); ++p)
      RT_COMPARE_REL(base.amplitudeM[static_cast<std::size_t>(p)], std::abs(r(p)), 1e-9);
  }

  void loadCasesAndErrors()
  {
    const model::Rotor rotor = thesisRotor();
    LoadCaseStudy study(rotor, thesisConfig(rotor));
    const SweepResult res =
      finishSweep(study.config(), study.probeNames(), study.run(), digestMeasured20Hz());
    QCOMPARE(res.tornado.size(), std::size_t(5));
    // Error definition of the thesis: (X_calc - X_meas)/X_meas*100 with X1 = 0.029 mm (digest).
    const std::size_t x1 = 0;
    QCOMPARE(res.probes[x1], std::string("X1"));
    QCOMPARE(res.errorPercent[0][x1], (res.items[0].amplitudeM[x1] - 0.029e-3) / 0.029e-3 * 100.0);
    // LC2 stiffens bearing 1 in x only: x amplitudes move, y amplitudes (coupled only through
    // the small gyroscopic term at 1200 rpm) move at least ten times less.
    const TornadoRow* lc2 = nullptr;
    for (const auto& t : res.tornado)
      if (t.caseName == "LC2")
        lc2 = &t;
    QVERIFY(lc2 != nullptr);
    QVERIFY(std::abs(lc2->highChangePercent[0]) > 10.0 * std::abs(lc2->highChangePercent[1]));
    // Tornado rows are sorted by descending swing.
    for (std::size_t k = 1; k < res.tornado.size(); ++k)
      QVERIFY(res.tornado[k - 1].swingPercent >= res.tornado[k].swingPercent);
    QVERIFY(sweepResultCsv(res).find("LC5,1.3000") != std::string::npos);
  }

  void shardsMergeBitIdentically()
  {
    const model::Rotor rotor = thesisRotor();
    LoadCaseStudy study(rotor, thesisConfig(rotor));
    const auto measured = std::optional<MeasuredAmplitudes>(digestMeasured20Hz());
    const std::string whole =
      sweepResultJson(finishSweep(study.config(), study.probeNames(), study.run(), measured));
    std::vector<std::string> shards;
    for (int k = 1; k <= 4; ++k)
    {
      Shard s{ k, 4 };
      shards.push_back(
        sweepShardJson(study.config(), study.probeNames(), study.run(s), s, measured));
    }
    QCOMPARE(sweepResultJson(mergeSweepShards(shards, {})), whole);
    shards.pop_back();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, mergeSweepShards(shards, {}));
  }

  void monteCarloEnvelopeAndShards()
  {
    const model::Rotor rotor = thesisRotor();
    const std::string specText = R"({"speeds_rpm": [900, 1200, 1800], "percentiles": [5, 50, 95],
      "parameters": [
        {"path": "bearings/*/kxx_n_per_m", "distribution": "normal", "mean": 1.0, "std": 0.1},
        {"path": "bearings/*/kyy_n_per_m", "distribution": "uniform", "min": 0.8, "max": 1.2},
        {"path": "disks/1/mass_kg", "distribution": "lognormal", "mu": 0.0, "sigma": 0.05}]})";
    MonteCarloSpec spec = parseMonteCarloSpec(specText, "spec.json");
    spec.samples = 60;
    spec.seed = 42;
    MonteCarloStudy study(rotor, spec);
    const MonteCarloResult whole = finishMonteCarlo(spec, study.probeNames(), study.run());
    // Sample factors follow their distributions: the normal's mean within 4 standard errors
    // (0.1 / sqrt(60)), the uniform's within its range.
    double mean = 0.0;
    for (const auto& s : whole.samples)
    {
      mean += s.factors[0] / 60.0;
      QVERIFY(s.factors[1] >= 0.8 && s.factors[1] <= 1.2);
    }
    QVERIFY(std::abs(mean - 1.0) < 4.0 * 0.1 / std::sqrt(60.0));
    for (std::size_t sp = 0; sp < 3; ++sp)
      for (std::size_t p = 0; p < whole.probes.size(); ++p)
      {
        QVERIFY(whole.envelope[0][sp][p] <= whole.envelope[1][sp][p]);
        QVERIFY(whole.envelope[1][sp][p] <= whole.envelope[2][sp][p]);
        QVERIFY(whole.envelope[2][sp][p] > whole.envelope[0][sp][p]); // a real spread
      }
    std::vector<std::string> shards;
    for (int k = 1; k <= 3; ++k)
    {
      Shard s{ k, 3 };
      shards.push_back(monteCarloShardJson(spec, study.probeNames(), study.run(s), s));
    }
    QCOMPARE(monteCarloResultJson(mergeMonteCarloShards(shards, {})), monteCarloResultJson(whole));
  }

  void monteCarloFastPathAgreesWithPlainPath()
  {
    // Monte Carlo samples by the fast path (bearings and disk mass restamped on the shaft
    // assembled once, sparse LU) and with a material parameter (re-assembly, sparse LU)
    // against the reference path (re-mesh, dense LU): same linear systems, so amplitudes agree
    // to 1e-9 relative (round-off).
    const model::Rotor rotor = thesisRotor();
    for (const char* third : { "disks/1/mass_kg", "materials/0/youngs_modulus_pa" })
    {
      const std::string specText =
        "{\"speeds_rpm\": [900, 1800], \"parameters\": ["
        "{\"path\": \"bearings/*/kxx_n_per_m\", \"distribution\": \"normal\", \"mean\": 1.0, "
        "\"std\": 0.1}, "
        "{\"path\": \"bearings/1/kyy_n_per_m\", \"distribution\": \"uniform\", \"min\": 0.8, "
        "\"max\": 1.2}, "
        "{\"path\": \"" +
        std::string(third) + "\", \"distribution\": \"lognormal\", \"mu\": 0.0, \"sigma\": 0.05}]}";
      MonteCarloSpec spec = parseMonteCarloSpec(specText, "spec.json");
      spec.samples = 8;
      MonteCarloStudy study(rotor, spec);
      QCOMPARE(study.fastPath(), std::string(third) == "disks/1/mass_kg");
      for (std::size_t i = 0; i < spec.samples; ++i)
      {
        const MonteCarloSample a = study.runSample(i), b = study.runSamplePlain(i);
        QCOMPARE(a.factors, b.factors);
        for (std::size_t sp = 0; sp < a.amplitudeM.size(); ++sp)
          for (std::size_t p = 0; p < a.amplitudeM[sp].size(); ++p)
            RT_COMPARE_REL(a.amplitudeM[sp][p], b.amplitudeM[sp][p], 1e-9);
      }
    }
  }

  void fastPathAgreesWithPlainPath()
  {
    // The fast path (shaft assembled once, bearing stamps on a sparse Z, sparse LU) against the
    // reference path (re-mesh, re-assemble, dense LU) for every item of LC1..LC5, plus a case
    // that takes the re-assembling branch (Young's modulus) and one on the unbalance. Both
    // solve the same linear system, so they agree to round-off: amplitude 1e-9 relative, phase
    // 1e-6 deg.
    const model::Rotor rotor = thesisRotor();
    SweepConfig config = thesisConfig(rotor);
    config.cases.push_back({ "E", "Young's modulus", { "materials/0/youngs_modulus_pa" } });
    config.cases.push_back({ "U", "unbalance", { "unbalances/0/magnitude_kg_m" } });
    LoadCaseStudy study(rotor, config);
    for (std::size_t c = 0; c < 5; ++c)
      QVERIFY(study.caseIsFast(c));
    QVERIFY(!study.caseIsFast(5));
    QVERIFY(study.caseIsFast(6));
    for (std::size_t i = 0; i < study.itemCount(); ++i)
    {
      const SweepItem fast = study.runItem(i);
      const SweepItem plain = study.runItemPlain(i);
      QCOMPARE(fast.index, plain.index);
      QCOMPARE(fast.factor, plain.factor);
      QCOMPARE(fast.amplitudeM.size(), plain.amplitudeM.size());
      for (std::size_t p = 0; p < fast.amplitudeM.size(); ++p)
      {
        RT_COMPARE_REL(fast.amplitudeM[p], plain.amplitudeM[p], 1e-9);
        double d = std::abs(fast.phaseDeg[p] - plain.phaseDeg[p]);
        d = std::min(d, 360.0 - d);
        QVERIFY2(d < 1e-6, qPrintable(QString("item %1 probe %2: %3 deg").arg(i).arg(p).arg(d)));
      }
    }
  }

  void tiedPathGrammarIsReadInOnePlace()
  {
    // The grammar of ParameterPath.h: addresses joined by '+' form one tied parameter. The split
    // keeps empty parts (which no address matches), so a stray '+' is an error, not ignored.
    QCOMPARE(tiedAddresses("bearings/0/kxx_n_per_m"),
             std::vector<std::string>{ "bearings/0/kxx_n_per_m" });
    QCOMPARE(tiedAddresses("bearings/0/kxx_n_per_m+bearings/1/kyy_n_per_m"),
             (std::vector<std::string>{ "bearings/0/kxx_n_per_m", "bearings/1/kyy_n_per_m" }));
    QCOMPARE(tiedAddresses("a++b"), (std::vector<std::string>{ "a", "", "b" }));
    QCOMPARE(tiedAddresses("a+"), (std::vector<std::string>{ "a", "" }));

    // What an address touches decides the incremental (fast) paths of the studies.
    QCOMPARE(addressEffect("bearings/1/cxx_n_s_per_m"), AddressEffect::BearingCoefficients);
    QCOMPARE(addressEffect("disks/0/mass_kg"), AddressEffect::DiskInertia);
    QCOMPARE(addressEffect("disks/0/position_m"), AddressEffect::Other);
    QCOMPARE(addressEffect("unbalances/0/phase_deg"), AddressEffect::UnbalanceLoad);
    QCOMPARE(addressEffect("unbalances/0/position_m"), AddressEffect::Other);
    QCOMPARE(addressEffect("materials/0/youngs_modulus_pa"), AddressEffect::Other);
    QVERIFY(IncrementalAssembly::covers(
      { "bearings/0/kxx_n_per_m+disks/0/mass_kg", "unbalances/0/magnitude_kg_m" }));
    QVERIFY(!IncrementalAssembly::covers({ "bearings/0/kxx_n_per_m+disks/0/position_m" }));
    QVERIFY(!IncrementalAssembly::covers({ "bearings/0/kxx_n_per_m+" }));
    QVERIFY(!everyAddressAffectsOnly(
      { "bearings/0/kxx_n_per_m+disks/0/mass_kg" },
      { AddressEffect::BearingCoefficients, AddressEffect::UnbalanceLoad }));

    // A tied path scales every address it names, and only those (exact: one multiplication).
    const model::Rotor rotor = thesisRotor();
    QVERIFY(rotor.bearings.size() >= 2);
    model::Rotor scaled = rotor;
    ParameterPath("bearings/0/kxx_n_per_m+bearings/1/kxx_n_per_m", rotor).scale(scaled, 1.25);
    for (std::size_t b = 0; b < 2; ++b)
    {
      QCOMPARE(scaled.bearings[b].coefficients.front().kxxNPerM,
               1.25 * rotor.bearings[b].coefficients.front().kxxNPerM);
      QCOMPARE(scaled.bearings[b].coefficients.front().kyyNPerM,
               rotor.bearings[b].coefficients.front().kyyNPerM);
    }
    QCOMPARE(ParameterPath("disks/0/polar_inertia_kg_m2", rotor).value(rotor),
             rotor.disks[0].polarInertiaKgM2);
    QCOMPARE(ParameterPath("materials/0/loss_factor", rotor).value(rotor),
             rotor.materials[0].lossFactor);
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             ParameterPath("bearings/0/kxx_n_per_m+", rotor));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             ParameterPath("bearings/0/kxx_n_per_m/", rotor));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ParameterPath("", rotor));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ParameterPath("shafts/0/kxx_n_per_m", rotor));
  }

  void badPathsAndSpecs()
  {
    const model::Rotor rotor = thesisRotor();
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             sim::ParameterPath("bearings/7/kxx_n_per_m", rotor));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             sim::ParameterPath("bearings/0/stiffness", rotor));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                             parseMonteCarloSpec("{\"speeds_rpm\": [1200], \"parameters\": "
                                                 "[{\"path\": \"x\", \"distribution\": \"beta\"}]}",
                                                 "bad.json"));
    QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseShard("5/4"));
  }
};

QTEST_GUILESS_MAIN(LoadCaseStudyTest)
#include "LoadCaseStudyTest.moc"
