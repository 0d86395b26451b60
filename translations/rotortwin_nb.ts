<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="nb_NO">
<context>
    <name>AnalysisJobs</name>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="265"/>
        <source>The model has no drive (/drive: motor inertia and coupling): a time response with speed control needs one. Add it in the model file.</source>
        <translation>Modellen har ingen drivlinje (/drive: motortreghet og kobling): en tidsrespons med turtallsregulering trenger en. Legg den til i modellfilen.</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="270"/>
        <source>Kp must be zero or positive (it is %1 N m s/rad).</source>
        <translation>Kp må være null eller positiv (den er %1 N m s/rad).</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="274"/>
        <source>Ki must be zero or positive (it is %1 N m/rad).</source>
        <translation>Ki må være null eller positiv (den er %1 N m/rad).</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="240"/>
        <source>Duration must be above 0 s (it is %1 s).</source>
        <translation>Varighet må være over 0 s (den er %1 s).</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="243"/>
        <source>Sample rate must be above 0 Hz (it is %1 Hz).</source>
        <translation>Samplingsrate må være over 0 Hz (den er %1 Hz).</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="247"/>
        <source>Duration times sample rate gives %1 samples; at most 2000000 are kept.</source>
        <translation>Varighet ganger samplingsrate gir %1 sampler; høyst 2000000 beholdes.</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="282"/>
        <source>Ramp time must be above 0 s (it is %1 s).</source>
        <translation>Rampetid må være over 0 s (den er %1 s).</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="286"/>
        <source>Ramp from and Ramp to must be zero or positive speeds.</source>
        <translation>Rampe fra og Rampe til må være null eller positive turtall.</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="290"/>
        <source>Reference speed must be zero or positive.</source>
        <translation>Referanseturtall må være null eller positivt.</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="298"/>
        <source>Operating speed must be zero or positive.</source>
        <translation>Driftsturtall må være null eller positivt.</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="302"/>
        <source>Sample rate must give at least 4 samples per revolution: at %1 rpm at least %2 Hz.</source>
        <translation>Samplingsraten må gi minst 4 sampler per omdreining: ved %1 o/min minst %2 Hz.</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="310"/>
        <source>Crack depth must be above 0 and below 1 (a/D, it is %1).</source>
        <translation>Sprekkdybden må være over 0 og under 1 (a/D, den er %1).</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="315"/>
        <source>Crack at must lie on the shaft, between 0 m and %1 m (it is %2 m).</source>
        <translation>Sprekk ved må ligge på akslingen, mellom 0 m og %1 m (den er %2 m).</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="327"/>
        <source>Unbalance response sweep</source>
        <translation>Ubalanserespons over turtall</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="330"/>
        <source>Time response with speed control</source>
        <translation>Tidsrespons med turtallsregulering</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="333"/>
        <source>Modes at the operating speed</source>
        <translation>Moder ved driftsturtall</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="336"/>
        <source>Campbell diagram</source>
        <translation>Campbell-diagram</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="339"/>
        <source>Critical speeds</source>
        <translation>Kritiske turtall</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="342"/>
        <source>Time response at constant speed</source>
        <translation>Tidsrespons ved konstant turtall</translation>
    </message>
</context>
<context>
    <name>AppSettings</name>
    <message>
        <location filename="../src/workbench/AppSettings.cpp" line="25"/>
        <source>System default</source>
        <translation>Systemets standard</translation>
    </message>
</context>
<context>
    <name>ComparePanel</name>
    <message>
        <source>Probe</source>
        <translation type="vanished">Probe</translation>
    </message>
    <message>
        <source>Measured 1x [%1 pk]</source>
        <translation type="vanished">Målt 1x [%1 pk]</translation>
    </message>
    <message>
        <source>Model 1x [%1 pk]</source>
        <translation type="vanished">Modell 1x [%1 pk]</translation>
    </message>
    <message>
        <source>Error [%]</source>
        <translation type="vanished">Feil [%]</translation>
    </message>
    <message>
        <source>χ = X_true/X_model</source>
        <translation type="vanished">χ = X_sann/X_modell</translation>
    </message>
    <message>
        <source>Measured lag [°]</source>
        <translation type="vanished">Målt faseforsinkelse [°]</translation>
    </message>
    <message>
        <source>Model lag [°]</source>
        <translation type="vanished">Modellens faseforsinkelse [°]</translation>
    </message>
    <message>
        <source>Δ phase [°]</source>
        <translation type="vanished">Δ fase [°]</translation>
    </message>
    <message>
        <source>Import a log with a keyphasor and probe channels to compare.</source>
        <translation type="vanished">Importer en logg med keyphasor og probekanaler for å sammenligne.</translation>
    </message>
    <message>
        <source>Model: %1</source>
        <translation type="vanished">Modell: %1</translation>
    </message>
    <message>
        <source>%1 at %2 rpm (%3 revolutions) against the model at the same speed</source>
        <translation type="vanished">%1 ved %2 o/min (%3 omdreininger) mot modellen ved samme turtall</translation>
    </message>
    <message>
        <source>Residual: model - measured, 1x amplitude [%]</source>
        <translation type="vanished">Residual: modell - målt, 1x amplitude [%]</translation>
    </message>
    <message>
        <source>error %</source>
        <translation type="vanished">feil %</translation>
    </message>
</context>
<context>
    <name>ImportPanel</name>
    <message>
        <source>&amp;Import</source>
        <translation type="vanished">&amp;Importer</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation type="vanished">Bla gjennom...</translation>
    </message>
    <message>
        <source>Choose or drop a log file (.csv .mat .lvm .uff .wav)</source>
        <translation type="vanished">Velg eller slipp en loggfil (.csv .mat .lvm .uff .wav)</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="vanished"> Hz</translation>
    </message>
    <message>
        <source>from file</source>
        <translation type="vanished">fra filen</translation>
    </message>
    <message>
        <source>Sample rate for files that do not state one</source>
        <translation type="vanished">Samplingsfrekvens for filer som ikke oppgir den</translation>
    </message>
    <message>
        <source>File:</source>
        <translation type="vanished">Fil:</translation>
    </message>
    <message>
        <source>Sample rate:</source>
        <translation type="vanished">Samplingsrate:</translation>
    </message>
    <message>
        <source>Channel</source>
        <translation type="vanished">Kanal</translation>
    </message>
    <message>
        <source>File unit</source>
        <translation type="vanished">Enhet i filen</translation>
    </message>
    <message>
        <source>Rate [Hz]</source>
        <translation type="vanished">Frekvens [Hz]</translation>
    </message>
    <message>
        <source>Samples</source>
        <translation type="vanished">Sampler</translation>
    </message>
    <message>
        <source>Role</source>
        <translation type="vanished">Rolle</translation>
    </message>
    <message>
        <source>Probe</source>
        <translation type="vanished">Probe</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation type="vanished">Enhet</translation>
    </message>
    <message>
        <source>Scale</source>
        <translation type="vanished">Skala</translation>
    </message>
    <message>
        <source>Choose a log</source>
        <translation type="vanished">Velg en logg</translation>
    </message>
    <message>
        <source>Rig logs (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;All files (*)</source>
        <translation type="vanished">Rigglogger (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;Alle filer (*)</translation>
    </message>
    <message numerus="yes">
        <source>%n channel(s)</source>
        <translation type="vanished">
            <numerusform>%n kanal</numerusform>
            <numerusform>%n kanaler</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n spectrum/spectra (frequency data)</source>
        <translation type="vanished">
            <numerusform>%n spektrum (frekvensdata)</numerusform>
            <numerusform>%n spektre (frekvensdata)</numerusform>
        </translation>
    </message>
    <message>
        <source>unused</source>
        <translation type="vanished">ubrukt</translation>
    </message>
    <message>
        <source>probe</source>
        <translation type="vanished">probe</translation>
    </message>
    <message>
        <source>keyphasor</source>
        <translation type="vanished">keyphasor</translation>
    </message>
    <message>
        <source>Choose a file first.</source>
        <translation type="vanished">Velg en fil først.</translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <source>&lt;model as opened&gt;</source>
        <translation type="vanished">&lt;modellen som åpnet&gt;</translation>
    </message>
    <message>
        <source>About RotorTwin</source>
        <translation type="vanished">Om RotorTwin</translation>
    </message>
    <message>
        <source>&lt;b&gt;RotorTwin&lt;/b&gt; %1&lt;br&gt;Digital-twin workbench for rotor test rigs (Bently Nevada RK 4).&lt;br&gt;GPL-3.0-or-later.</source>
        <translation type="vanished">&lt;b&gt;RotorTwin&lt;/b&gt; %1&lt;br&gt;Digital tvilling-arbeidsbenk for rotorrigger (Bently Nevada RK 4).&lt;br&gt;GPL-3.0-or-later.</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="vanished">&amp;Fil</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="vanished">R&amp;ediger</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="vanished">&amp;Vis</translation>
    </message>
    <message>
        <source>&amp;Analysis</source>
        <translation type="vanished">&amp;Analyse</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="vanished">&amp;Hjelp</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation type="vanished">Åpne &amp;nylige</translation>
    </message>
    <message>
        <source>Time traces</source>
        <translation type="vanished">Tidsforløp</translation>
    </message>
    <message>
        <source>Orbits</source>
        <translation type="vanished">Baner</translation>
    </message>
    <message>
        <source>Spectrum</source>
        <translation type="vanished">Spektrum</translation>
    </message>
    <message>
        <source>Bode</source>
        <translation type="vanished">Bode</translation>
    </message>
    <message>
        <source>Polar</source>
        <translation type="vanished">Polar</translation>
    </message>
    <message>
        <source>Campbell</source>
        <translation type="vanished">Campbell</translation>
    </message>
    <message>
        <source>Waterfall</source>
        <translation type="vanished">Fossefallsdiagram</translation>
    </message>
    <message>
        <source>Mode shapes</source>
        <translation type="vanished">Modeformer</translation>
    </message>
    <message>
        <source>3D shaft</source>
        <translation type="vanished">3D-aksel</translation>
    </message>
    <message>
        <source>Import</source>
        <translation type="vanished">Import</translation>
    </message>
    <message>
        <source>Modal identification</source>
        <translation type="vanished">Modal identifikasjon</translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="vanished">Modell</translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation type="vanished">Simulering</translation>
    </message>
    <message>
        <source>Compare</source>
        <translation type="vanished">Sammenlign</translation>
    </message>
    <message>
        <source>History</source>
        <translation type="vanished">Historikk</translation>
    </message>
    <message>
        <source>&amp;Open model...</source>
        <translation type="vanished">Åpne &amp;modell...</translation>
    </message>
    <message>
        <source>&amp;Open project or model...</source>
        <translation type="vanished">&amp;Åpne prosjekt eller modell...</translation>
    </message>
    <message>
        <source>&amp;Import log...</source>
        <translation type="vanished">&amp;Importer logg...</translation>
    </message>
    <message>
        <source>&amp;Save project</source>
        <translation type="vanished">&amp;Lagre prosjekt</translation>
    </message>
    <message>
        <source>Save project &amp;as...</source>
        <translation type="vanished">Lagre prosjekt &amp;som...</translation>
    </message>
    <message>
        <source>Export &amp;report (HTML/PDF)...</source>
        <translation type="vanished">Eksporter &amp;rapport (HTML/PDF)...</translation>
    </message>
    <message>
        <source>&amp;Export current view (PNG/SVG/CSV)...</source>
        <translation type="vanished">&amp;Eksporter gjeldende visning (PNG/SVG/CSV)...</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="vanished">&amp;Avslutt</translation>
    </message>
    <message>
        <source>&amp;Settings...</source>
        <translation type="vanished">&amp;Innstillinger...</translation>
    </message>
    <message>
        <source>&amp;Run analysis</source>
        <translation type="vanished">&amp;Kjør analyse</translation>
    </message>
    <message>
        <source>&amp;Cancel analysis</source>
        <translation type="vanished">&amp;Avbryt analyse</translation>
    </message>
    <message>
        <source>&amp;About RotorTwin</source>
        <translation type="vanished">&amp;Om RotorTwin</translation>
    </message>
    <message>
        <source>Show %1</source>
        <translation type="vanished">Vis %1</translation>
    </message>
    <message>
        <source>Units: displacement %1 pk, speed rpm, frequency Hz, stiffness N/m, damping N s/m</source>
        <translation type="vanished">Enheter: forskyvning %1 pk, turtall o/min, frekvens Hz, stivhet N/m, demping N s/m</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation type="vanished">uten navn</translation>
    </message>
    <message>
        <source>Model: %1, L = %2 m, %3 disks, %4 bearings, %5 probes</source>
        <translation type="vanished">Modell: %1, L = %2 m, %3 skiver, %4 lagre, %5 prober</translation>
    </message>
    <message>
        <source>Cannot open model</source>
        <translation type="vanished">Kan ikke åpne modellen</translation>
    </message>
    <message>
        <source>Logs not found: %1</source>
        <translation type="vanished">Fant ikke logger: %1</translation>
    </message>
    <message>
        <source>Cannot open project</source>
        <translation type="vanished">Kan ikke åpne prosjektet</translation>
    </message>
    <message>
        <source>Cannot save project</source>
        <translation type="vanished">Kan ikke lagre prosjektet</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation type="vanished">Lagret %1</translation>
    </message>
    <message>
        <source>Cannot import log</source>
        <translation type="vanished">Kan ikke importere loggen</translation>
    </message>
    <message>
        <source>Recover unsaved work?</source>
        <translation type="vanished">Gjenopprette ulagret arbeid?</translation>
    </message>
    <message>
        <source>RotorTwin did not close normally. Recover the project as it was at the last autosave (%1)?</source>
        <translation type="vanished">RotorTwin ble ikke avsluttet normalt. Gjenopprette prosjektet slik det var ved siste autolagring (%1)?</translation>
    </message>
    <message>
        <source>Recovered the autosaved project</source>
        <translation type="vanished">Gjenopprettet det autolagrede prosjektet</translation>
    </message>
    <message>
        <source>Recovery failed</source>
        <translation type="vanished">Gjenoppretting mislyktes</translation>
    </message>
    <message>
        <source>Model: %1</source>
        <translation type="vanished">Modell: %1</translation>
    </message>
    <message>
        <source>Model response %1 ms</source>
        <translation type="vanished">Modellrespons %1 ms</translation>
    </message>
    <message>
        <source>Signal</source>
        <translation type="vanished">Signal</translation>
    </message>
    <message>
        <source> (simulated)</source>
        <translation type="vanished"> (simulert)</translation>
    </message>
    <message>
        <source>%1 model (live)</source>
        <translation type="vanished">%1 modell (direkte)</translation>
    </message>
    <message>
        <source>%1 measured</source>
        <translation type="vanished">%1 målt</translation>
    </message>
    <message>
        <source>model z = %1 m</source>
        <translation type="vanished">modell z = %1 m</translation>
    </message>
    <message>
        <source>Operating deflection at %1 rpm</source>
        <translation type="vanished">Driftsutbøyning ved %1 o/min</translation>
    </message>
    <message>
        <source>1x unbalance response</source>
        <translation type="vanished">1x ubalanserespons</translation>
    </message>
    <message>
        <source>normalised</source>
        <translation type="vanished">normalisert</translation>
    </message>
    <message>
        <source>Modes at %1 rpm</source>
        <translation type="vanished">Moder ved %1 o/min</translation>
    </message>
    <message>
        <source>mode %1: %2 Hz %3</source>
        <translation type="vanished">mode %1: %2 Hz %3</translation>
    </message>
    <message>
        <source>1x operating deflection at %1 rpm</source>
        <translation type="vanished">1x driftsutbøyning ved %1 o/min</translation>
    </message>
    <message>
        <source>1x peak %1 rpm</source>
        <translation type="vanished">1x topp %1 o/min</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation type="vanished">Ulagrede endringer</translation>
    </message>
    <message>
        <source>The project has unsaved changes. Save them?</source>
        <translation type="vanished">Prosjektet har ulagrede endringer. Lagre dem?</translation>
    </message>
    <message>
        <source>Open a rotor model</source>
        <translation type="vanished">Åpne en rotormodell</translation>
    </message>
    <message>
        <source>Rotor models (*.rotor.json)</source>
        <translation type="vanished">Rotormodeller (*.rotor.json)</translation>
    </message>
    <message>
        <source>Open</source>
        <translation type="vanished">Åpne</translation>
    </message>
    <message>
        <source>Projects and models (*.rotortwin.json *.rotor.json);;All files (*)</source>
        <translation type="vanished">Prosjekter og modeller (*.rotortwin.json *.rotor.json);;Alle filer (*)</translation>
    </message>
    <message>
        <source>Save project</source>
        <translation type="vanished">Lagre prosjekt</translation>
    </message>
    <message>
        <source>RotorTwin projects (*.rotortwin.json)</source>
        <translation type="vanished">RotorTwin-prosjekter (*.rotortwin.json)</translation>
    </message>
    <message>
        <source>Export report</source>
        <translation type="vanished">Eksporter rapport</translation>
    </message>
    <message>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation type="vanished">PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <source>Report</source>
        <translation type="vanished">Rapport</translation>
    </message>
    <message>
        <source>Report written to %1</source>
        <translation type="vanished">Rapport skrevet til %1</translation>
    </message>
    <message>
        <source>Export 3D view</source>
        <translation type="vanished">Eksporter 3D-visning</translation>
    </message>
    <message>
        <source>PNG image (*.png)</source>
        <translation type="vanished">PNG-bilde (*.png)</translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="vanished">Eksport</translation>
    </message>
    <message>
        <source>Export view</source>
        <translation type="vanished">Eksporter visning</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG image (*.svg);;CSV data (*.csv)</source>
        <translation type="vanished">PNG-bilde (*.png);;SVG-bilde (*.svg);;CSV-data (*.csv)</translation>
    </message>
</context>
<context>
    <name>ModalPanel</name>
    <message>
        <source>&amp;Identify</source>
        <translation type="vanished">&amp;Identifiser</translation>
    </message>
    <message>
        <source>&amp;Accept into model</source>
        <translation type="vanished">&amp;Godta i modellen</translation>
    </message>
    <message>
        <source> Hz</source>
        <translation type="vanished"> Hz</translation>
    </message>
    <message>
        <source> kg</source>
        <translation type="vanished"> kg</translation>
    </message>
    <message>
        <source>Mass for k = (2π fn)² m and c = 2 m ζ (2π fn); an equivalent value</source>
        <translation type="vanished">Masse for k = (2π fn)² m og c = 2 m ζ (2π fn); en ekvivalent verdi</translation>
    </message>
    <message>
        <source>Method</source>
        <translation type="vanished">Metode</translation>
    </message>
    <message>
        <source>fn [Hz]</source>
        <translation type="vanished">fn [Hz]</translation>
    </message>
    <message>
        <source>ζ</source>
        <translation type="vanished">ζ</translation>
    </message>
    <message>
        <source>k [N/m]</source>
        <translation type="vanished">k [N/m]</translation>
    </message>
    <message>
        <source>c [N s/m]</source>
        <translation type="vanished">c [N s/m]</translation>
    </message>
    <message>
        <source>Hammer test log:</source>
        <translation type="vanished">Hammertest-logg:</translation>
    </message>
    <message>
        <source>Channel:</source>
        <translation type="vanished">Kanal:</translation>
    </message>
    <message>
        <source>Band:</source>
        <translation type="vanished">Bånd:</translation>
    </message>
    <message>
        <source>Mass:</source>
        <translation type="vanished">Masse:</translation>
    </message>
    <message>
        <source>Into bearing:</source>
        <translation type="vanished">Inn i lager:</translation>
    </message>
    <message>
        <source>(project only)</source>
        <translation type="vanished">(bare prosjektet)</translation>
    </message>
    <message>
        <source>Import a hammer-test log first.</source>
        <translation type="vanished">Importer en hammertest-logg først.</translation>
    </message>
    <message>
        <source>Decay</source>
        <translation type="vanished">Utsvingning</translation>
    </message>
    <message>
        <source>peak + half power</source>
        <translation type="vanished">topp + halv effekt</translation>
    </message>
    <message>
        <source>log decrement</source>
        <translation type="vanished">logaritmisk dekrement</translation>
    </message>
    <message>
        <source>Stabilisation diagram (LSCF)</source>
        <translation type="vanished">Stabiliseringsdiagram (LSCF)</translation>
    </message>
    <message>
        <source>stable</source>
        <translation type="vanished">stabil</translation>
    </message>
    <message>
        <source>not stable</source>
        <translation type="vanished">ikke stabil</translation>
    </message>
    <message>
        <source>Frequency [Hz]</source>
        <translation type="vanished">Frekvens [Hz]</translation>
    </message>
    <message>
        <source>Model order</source>
        <translation type="vanished">Modellorden</translation>
    </message>
    <message>
        <source>LSCF stable pole</source>
        <translation type="vanished">stabil LSCF-pol</translation>
    </message>
    <message>
        <source>Identification failed: %1</source>
        <translation type="vanished">Identifikasjon mislyktes: %1</translation>
    </message>
    <message>
        <source>No peak found in the band.</source>
        <translation type="vanished">Ingen topp funnet i båndet.</translation>
    </message>
    <message numerus="yes">
        <source>%n result(s); select one and accept it.</source>
        <translation type="vanished">
            <numerusform>%n resultat; velg det og godta det.</numerusform>
            <numerusform>%n resultater; velg ett og godta det.</numerusform>
        </translation>
    </message>
    <message>
        <source>Select a result to accept.</source>
        <translation type="vanished">Velg et resultat å godta.</translation>
    </message>
    <message>
        <source>Identified %1 = %2 N/m into %3</source>
        <translation type="vanished">Identifisert %1 = %2 N/m inn i %3</translation>
    </message>
    <message>
        <source>Rejected: %1</source>
        <translation type="vanished">Avvist: %1</translation>
    </message>
    <message>
        <source>Accepted fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.</source>
        <translation type="vanished">Godtok fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.</translation>
    </message>
</context>
<context>
    <name>ModelEditorPanel</name>
    <message>
        <source>Shaft</source>
        <translation type="vanished">Aksling</translation>
    </message>
    <message>
        <source>Disks</source>
        <translation type="vanished">Skiver</translation>
    </message>
    <message>
        <source>Bearings</source>
        <translation type="vanished">Lagre</translation>
    </message>
    <message>
        <source>Probes</source>
        <translation type="vanished">Prober</translation>
    </message>
    <message>
        <source>Unbalances</source>
        <translation type="vanished">Ubalanser</translation>
    </message>
    <message>
        <source>Add</source>
        <translation type="vanished">Legg til</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="vanished">Fjern</translation>
    </message>
    <message>
        <source>Length [m]</source>
        <translation type="vanished">Lengde [m]</translation>
    </message>
    <message>
        <source>Outer Ø start [m]</source>
        <translation type="vanished">Ytre Ø start [m]</translation>
    </message>
    <message>
        <source>Outer Ø end [m]</source>
        <translation type="vanished">Ytre Ø slutt [m]</translation>
    </message>
    <message>
        <source>Inner Ø start [m]</source>
        <translation type="vanished">Indre Ø start [m]</translation>
    </message>
    <message>
        <source>Inner Ø end [m]</source>
        <translation type="vanished">Indre Ø slutt [m]</translation>
    </message>
    <message>
        <source>Material</source>
        <translation type="vanished">Materiale</translation>
    </message>
    <message>
        <source>Name</source>
        <translation type="vanished">Navn</translation>
    </message>
    <message>
        <source>Position [m]</source>
        <translation type="vanished">Posisjon [m]</translation>
    </message>
    <message>
        <source>Mass [kg]</source>
        <translation type="vanished">Masse [kg]</translation>
    </message>
    <message>
        <source>Ip [kg m²]</source>
        <translation type="vanished">Ip [kg m²]</translation>
    </message>
    <message>
        <source>Id [kg m²]</source>
        <translation type="vanished">Id [kg m²]</translation>
    </message>
    <message>
        <source>Angle [°]</source>
        <translation type="vanished">Vinkel [°]</translation>
    </message>
    <message>
        <source>m e [kg m]</source>
        <translation type="vanished">m e [kg m]</translation>
    </message>
    <message>
        <source>Phase [°]</source>
        <translation type="vanished">Fase [°]</translation>
    </message>
    <message>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation type="vanished">%1: «%2» er ikke et tall</translation>
    </message>
    <message>
        <source>Set %1 of %2 %3</source>
        <translation type="vanished">Sett %1 i %2 %3</translation>
    </message>
    <message>
        <source>Rejected: </source>
        <translation type="vanished">Avvist: </translation>
    </message>
    <message>
        <source>Add to %1</source>
        <translation type="vanished">Legg til i %1</translation>
    </message>
    <message>
        <source>Remove from %1</source>
        <translation type="vanished">Fjern fra %1</translation>
    </message>
    <message>
        <source>No bearing to tune</source>
        <translation type="vanished">Ingen lagre å justere</translation>
    </message>
    <message>
        <source>Live tuning: bearing &quot;%1&quot;%2</source>
        <translation type="vanished">Direkte justering: lager «%1»%2</translation>
    </message>
    <message>
        <source> (tabulated: the whole table scales)</source>
        <translation type="vanished"> (tabulert: hele tabellen skaleres)</translation>
    </message>
    <message>
        <source>Tune %1 of %2</source>
        <translation type="vanished">Juster %1 i %2</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="40"/>
        <source>%1: unit &quot;%2&quot; is not a length; map it with a scale to mm or m</source>
        <translation>%1: enheten «%2» er ikke en lengde; koble den med en skala til mm eller m</translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="103"/>
        <source>%1 is a table of measured 1X vectors (speed, amplitude and phase per row; RotorTwin reads it with its layout &quot;%2&quot;), not a log of samples over time, so there is nothing to import as a log and no sample rate to enter. To see the model against it, name it in the &quot;measurements&quot; list of the model file and open that model, as models/rk4-two-disk-fitted.rotor.json does with its copy of the RK 4 campaign&apos;s tables. To balance with it, choose it as a vector table in Analysis &gt; Balancing.</source>
        <translation>%1 er en tabell over målte 1X-vektorer (turtall, amplitude og fase per rad; RotorTwin leser den med oppsettet «%2»), ikke en logg med sampler over tid, så det er ingenting å importere som logg og ingen samplingsrate å skrive inn. For å se modellen mot den, før den opp i listen &quot;measurements&quot; i modellfilen og åpne den modellen, slik models/rk4-two-disk-fitted.rotor.json gjør med sin kopi av RK 4-kampanjens tabeller. For å balansere med den, velg den som vektortabell i Analyse &gt; Balansering.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="117"/>
        <source>. Enter the sample rate in the Sample rate field above.</source>
        <translation>. Skriv inn samplingsraten i feltet Samplingsrate over.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="118"/>
        <source>. Import the file through the Import panel and enter its sample rate there.</source>
        <translation>. Importer filen i Import-panelet og skriv inn samplingsraten der.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="122"/>
        <source>. Nothing was imported; copy the file again from where it was recorded.</source>
        <translation>. Ingenting ble importert; kopier filen på nytt fra der den ble tatt opp.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="140"/>
        <source>Channel %1: the scale must be a finite, non-zero number</source>
        <translation>Kanal %1: skalaen må være et endelig tall forskjellig fra null</translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="150"/>
        <source>Channel %1: the model has no probe named &quot;%2&quot;</source>
        <translation>Kanal %1: modellen har ingen probe som heter «%2»</translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="153"/>
        <source>Channel %1: probe %2 is already mapped to another channel</source>
        <translation>Kanal %1: probe %2 er allerede koblet til en annen kanal</translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="158"/>
        <source>Only one channel can be the keyphasor (%1 are)</source>
        <translation>Bare én kanal kan være keyphasor (%1 er det)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ReportWriter.cpp" line="285"/>
        <source>%1: the PDF could not be written</source>
        <translation>%1: PDF-filen kunne ikke skrives</translation>
    </message>
    <message>
        <location filename="../src/workbench/ReportWriter.cpp" line="269"/>
        <location filename="../src/workbench/ReportWriter.cpp" line="299"/>
        <location filename="../src/workbench/ReportWriter.cpp" line="307"/>
        <location filename="../src/workbench/ReportWriter.cpp" line="314"/>
        <source>%1: cannot write: %2</source>
        <translation>%1: kan ikke skrive: %2</translation>
    </message>
    <message>
        <source>%1: not in log &apos;%2&apos; (left out)</source>
        <translation type="vanished">%1: finnes ikke i loggen «%2» (utelatt)</translation>
    </message>
    <message>
        <source>%1: channel &apos;%2&apos; is in &apos;%3&apos;, not a length (left out)</source>
        <translation type="vanished">%1: kanalen «%2» er i «%3», ikke en lengde (utelatt)</translation>
    </message>
    <message>
        <source>%1: the measured vector is NaN (non-finite samples in &apos;%2&apos;; left out)</source>
        <translation type="vanished">%1: den målte vektoren er NaN (ikke-endelige sampler i «%2»; utelatt)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="126"/>
        <source>every bearing</source>
        <translation>alle lagre</translation>
    </message>
    <message>
        <source>disk %1</source>
        <translation type="vanished">skive %1</translation>
    </message>
    <message>
        <source>bearing %1</source>
        <translation type="vanished">lager %1</translation>
    </message>
    <message>
        <source>node %1</source>
        <translation type="vanished">node %1</translation>
    </message>
    <message>
        <source>unbalance</source>
        <translation type="vanished">ubalanse</translation>
    </message>
    <message>
        <source>force</source>
        <translation type="vanished">kraft</translation>
    </message>
    <message>
        <source>force and moment</source>
        <translation type="vanished">kraft og moment</translation>
    </message>
    <message>
        <source>%1 g mm</source>
        <translation type="vanished">%1 g mm</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="74"/>
        <source>The model has no probes: add the rig&apos;s probes in the Model panel (the measured vectors are compared probe by probe).</source>
        <translation>Modellen har ingen prober: legg til riggens prober i Modell-panelet (de målte vektorene sammenlignes probe for probe).</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="77"/>
        <source>No log loaded: import a run with probe channels and a keyphasor (File &gt; Import log).</source>
        <translation>Ingen logg er lastet: importer en kjøring med probekanaler og en keyphasor (Fil &gt; Importer logg).</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="81"/>
        <source>Log &apos;%1&apos; is no longer loaded.</source>
        <translation>Loggen «%1» er ikke lenger lastet.</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="83"/>
        <source>Log &apos;%1&apos; has no keyphasor channel: map one in the Import panel (the 1x and 2x vectors need the shaft angle).</source>
        <translation>Loggen «%1» har ingen keyphasor-kanal: koble en i Import-panelet (1x- og 2x-vektorene trenger akslingsvinkelen).</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="90"/>
        <source>Log &apos;%1&apos; has no channel mapped to a model probe: map the probe channels in the Import panel.</source>
        <translation>Loggen «%1» har ingen kanal koblet til en probe i modellen: koble probekanalene i Import-panelet.</translation>
    </message>
    <message>
        <source>The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 µm): the 2x fit describes noise, not a fault.</source>
        <translation type="vanished">Målt 2x (høyst %1 µm) er under 1 % av 1x (%2 µm): 2x-tilpasningen beskriver støy, ikke en feil.</translation>
    </message>
    <message>
        <source>bearing envelope</source>
        <translation type="vanished">lager, omhyllingsspekter</translation>
    </message>
    <message>
        <source>%1: envelope band %2-%3 Hz</source>
        <translation type="vanished">%1: omhyllingsbånd %2-%3 Hz</translation>
    </message>
    <message>
        <source>No residual monitor: it compares the 1x and 2x vectors with the twin&apos;s and needs a keyphasor; the spectral and bearing rules ran at %1 rpm (%2).</source>
        <translation type="vanished">Ingen residualovervåking: den sammenligner 1x- og 2x-vektorene med tvillingens og trenger en keyphasor; spektral- og lagerreglene kjørte ved %1 o/min (%2).</translation>
    </message>
    <message>
        <source>Bearing defect frequencies at %1 rpm: FTF %2, BPFO %3, BPFI %4, 2x BSF %5 Hz.</source>
        <translation type="vanished">Lagerfeilfrekvenser ved %1 o/min: FTF %2, BPFO %3, BPFI %4, 2x BSF %5 Hz.</translation>
    </message>
    <message>
        <source>keyphasor</source>
        <translation type="vanished">keyphasor</translation>
    </message>
    <message>
        <source>Residual monitor: every probe and order within its threshold (the log agrees with the twin at %1 rpm).</source>
        <translation type="vanished">Residualovervåking: alle prober og ordener innenfor terskelen (loggen stemmer med tvillingen ved %1 o/min).</translation>
    </message>
    <message>
        <source>twin residual</source>
        <translation type="vanished">tvillingresidual</translation>
    </message>
    <message>
        <source>spectrum</source>
        <translation type="vanished">spektrum</translation>
    </message>
    <message>
        <source>%1: ISO 10816-1 zone %2 (%3 mm/s RMS)</source>
        <translation type="vanished">%1: ISO 10816-1 sone %2 (%3 mm/s RMS)</translation>
    </message>
    <message>
        <source>orbit / full spectrum</source>
        <translation type="vanished">banekurve / fullt spektrum</translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="41"/>
        <source>FRF magnitude |H|</source>
        <translation>FRF-størrelse |H|</translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="42"/>
        <source>FRF magnitude |H| [%1]</source>
        <translation>FRF-størrelse |H| [%1]</translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="45"/>
        <source>Amplitude (as in the file)</source>
        <translation>Amplitude (som i filen)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="46"/>
        <source>Amplitude [%1] (as in the file)</source>
        <translation>Amplitude [%1] (som i filen)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="71"/>
        <source>This log holds no time series, only frequency data (%1).
It is shown in the Spectrum view.</source>
        <translation>Denne loggen har ingen tidsserier, bare frekvensdata (%1).
Den vises i Spektrum-visningen.</translation>
    </message>
</context>
<context>
    <name>QPlatformTheme</name>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="14"/>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="15"/>
        <source>Save</source>
        <translation>Lagre</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="16"/>
        <source>Save All</source>
        <translation>Lagre alle</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="17"/>
        <source>Open</source>
        <translation>Åpne</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="18"/>
        <source>&amp;Yes</source>
        <translation>&amp;Ja</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="19"/>
        <source>Yes to &amp;All</source>
        <translation>Ja til &amp;alle</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="20"/>
        <source>&amp;No</source>
        <translation>&amp;Nei</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="21"/>
        <source>N&amp;o to All</source>
        <translation>N&amp;ei til alle</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="22"/>
        <source>Abort</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="23"/>
        <source>Retry</source>
        <translation>Prøv igjen</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="24"/>
        <source>Ignore</source>
        <translation>Ignorer</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="25"/>
        <source>Close</source>
        <translation>Lukk</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="26"/>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="27"/>
        <source>Discard</source>
        <translation>Forkast</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="28"/>
        <source>Help</source>
        <translation>Hjelp</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="29"/>
        <source>Apply</source>
        <translation>Bruk</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="30"/>
        <source>Reset</source>
        <translation>Tilbakestill</translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="31"/>
        <source>Restore Defaults</source>
        <translation>Gjenopprett standardverdier</translation>
    </message>
</context>
<context>
    <name>RotorSchematicWidget</name>
    <message>
        <source>Click a section, disk, bearing, probe or unbalance to edit it</source>
        <translation type="vanished">Klikk på en seksjon, skive, lager, probe eller ubalanse for å redigere den</translation>
    </message>
    <message>
        <source>No shaft sections</source>
        <translation type="vanished">Ingen akslingsseksjoner</translation>
    </message>
    <message>
        <source>%1 nodes, L = %2 m</source>
        <translation type="vanished">%1 noder, L = %2 m</translation>
    </message>
</context>
<context>
    <name>RunNaming</name>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="17"/>
        <source>Unbalance</source>
        <translation>Ubalanse</translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="19"/>
        <source>Time response</source>
        <translation>Tidsrespons</translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="21"/>
        <source>Constant-speed response</source>
        <translation>Respons ved konstant turtall</translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="23"/>
        <source>Modes</source>
        <translation>Egenmoder</translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="25"/>
        <source>Campbell</source>
        <translation>Campbell</translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="27"/>
        <source>Critical speeds</source>
        <translation>Kritiske turtall</translation>
    </message>
</context>
<context>
    <name>SettingsDialog</name>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="9"/>
        <source>Settings</source>
        <translation>Innstillinger</translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="16"/>
        <source>&amp;Language:</source>
        <translation>&amp;Språk:</translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="25"/>
        <source>&amp;Displacement unit:</source>
        <translation>&amp;Forskyvningsenhet:</translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="34"/>
        <source>&amp;Autosave every:</source>
        <translation>&amp;Autolagre hvert:</translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="40"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="50"/>
        <source>A new language applies to menus at once and to every panel after a restart.</source>
        <translation>Et nytt språk gjelder menyene straks og alle paneler etter omstart.</translation>
    </message>
</context>
<context>
    <name>SimulationPanel</name>
    <message>
        <source>&amp;Run</source>
        <translation type="vanished">&amp;Kjør</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="vanished">Avbryt</translation>
    </message>
    <message>
        <source> rpm</source>
        <translation type="vanished"> o/min</translation>
    </message>
    <message>
        <source>Double-click to rename; checked runs are drawn in the views</source>
        <translation type="vanished">Dobbeltklikk for å gi nytt navn; avkryssede kjøringer tegnes i visningene</translation>
    </message>
    <message>
        <source>Remove run</source>
        <translation type="vanished">Fjern kjøring</translation>
    </message>
    <message>
        <source>Analysis:</source>
        <translation type="vanished">Analyse:</translation>
    </message>
    <message>
        <source>Speed from:</source>
        <translation type="vanished">Turtall fra:</translation>
    </message>
    <message>
        <source>Speed to:</source>
        <translation type="vanished">Turtall til:</translation>
    </message>
    <message>
        <source>Speed steps:</source>
        <translation type="vanished">Turtallssteg:</translation>
    </message>
    <message>
        <source>Operating speed:</source>
        <translation type="vanished">Driftsturtall:</translation>
    </message>
    <message>
        <source>Modes:</source>
        <translation type="vanished">Moder:</translation>
    </message>
    <message>
        <source>Runs:</source>
        <translation type="vanished">Kjøringer:</translation>
    </message>
    <message>
        <source>Speed to must be above speed from.</source>
        <translation type="vanished">Turtall til må være over turtall fra.</translation>
    </message>
    <message>
        <source>Running %1 ...</source>
        <translation type="vanished">Kjører %1 ...</translation>
    </message>
    <message>
        <source>Cancelling ...</source>
        <translation type="vanished">Avbryter ...</translation>
    </message>
    <message>
        <source>Cancelled; nothing was added.</source>
        <translation type="vanished">Avbrutt; ingenting ble lagt til.</translation>
    </message>
    <message>
        <source>Failed: %1</source>
        <translation type="vanished">Mislyktes: %1</translation>
    </message>
    <message>
        <source>Done in %1 ms.</source>
        <translation type="vanished">Ferdig på %1 ms.</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::BodeView</name>
    <message>
        <location filename="../src/views/BodeView.cpp" line="25"/>
        <source>Speed [rpm]</source>
        <translation>Turtall [o/min]</translation>
    </message>
    <message>
        <location filename="../src/views/BodeView.cpp" line="58"/>
        <source>Amplitude [%1 0-pk]</source>
        <translation>Amplitude [%1 0-pk]</translation>
    </message>
    <message>
        <location filename="../src/views/BodeView.cpp" line="59"/>
        <source>Phase lag [deg]</source>
        <translation>Faseforsinkelse [grader]</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::CampbellView</name>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="25"/>
        <source>Spin speed [rpm]</source>
        <translation>Turtall [o/min]</translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="26"/>
        <source>Natural frequency [Hz]</source>
        <translation>Egenfrekvens [Hz]</translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="88"/>
        <source>Forward whirl</source>
        <translation>Medløpende virvling</translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="89"/>
        <source>Backward whirl</source>
        <translation>Motløpende virvling</translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="90"/>
        <source>Whirl not determined</source>
        <translation>Virvelretning ikke bestemt</translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="114"/>
        <location filename="../src/views/CampbellView.cpp" line="124"/>
        <source>%1x</source>
        <translation>%1x</translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="132"/>
        <source>Critical speed</source>
        <translation>Kritisk turtall</translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="142"/>
        <source>%1 rpm</source>
        <translation>%1 o/min</translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="143"/>
        <source>%1: %2 rpm</source>
        <translation>%1: %2 o/min</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ChartViewBase</name>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="300"/>
        <location filename="../src/views/ChartViewBase.cpp" line="304"/>
        <location filename="../src/views/ChartViewBase.cpp" line="312"/>
        <location filename="../src/views/ChartViewBase.cpp" line="327"/>
        <location filename="../src/views/ChartViewBase.cpp" line="335"/>
        <location filename="../src/views/ChartViewBase.cpp" line="350"/>
        <location filename="../src/views/ChartViewBase.cpp" line="493"/>
        <location filename="../src/views/ChartViewBase.cpp" line="496"/>
        <source>Cannot write %1: %2</source>
        <translation>Kan ikke skrive %1: %2</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="302"/>
        <source>Cannot encode the PNG image %1</source>
        <translation>Kan ikke kode PNG-bildet %1</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="937"/>
        <source>Reset zoom</source>
        <translation>Tilbakestill zoom</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="942"/>
        <source>Export chart</source>
        <translation>Eksporter diagram</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="949"/>
        <source>Export failed</source>
        <translation>Eksporten mislyktes</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="952"/>
        <source>Export PNG...</source>
        <translation>Eksporter PNG...</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="954"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-bilde (*.png)</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="956"/>
        <source>Export SVG...</source>
        <translation>Eksporter SVG...</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="958"/>
        <source>SVG image (*.svg)</source>
        <translation>SVG-bilde (*.svg)</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="960"/>
        <source>Export PDF...</source>
        <translation>Eksporter PDF...</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="963"/>
        <source>PDF document (*.pdf)</source>
        <translation>PDF-dokument (*.pdf)</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="965"/>
        <source>Export data as CSV...</source>
        <translation>Eksporter data som CSV...</translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="967"/>
        <source>CSV table (*.csv)</source>
        <translation>CSV-tabell (*.csv)</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ModeShapeView</name>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="23"/>
        <source>Axial position z [mm]</source>
        <translation>Aksial posisjon z [mm]</translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="62"/>
        <source>Deflection [%1]</source>
        <translation>Utbøyning [%1]</translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="72"/>
        <source> (x plane)</source>
        <translation> (x-planet)</translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="73"/>
        <source> (y plane)</source>
        <translation> (y-planet)</translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="111"/>
        <source>FE nodes</source>
        <translation>FE-noder</translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="122"/>
        <source>Bearings, disks, probes</source>
        <translation>Lagre, skiver, prober</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::OrbitView</name>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="26"/>
        <source>x [µm]</source>
        <translation>x [µm]</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="27"/>
        <source>y [µm]</source>
        <translation>y [µm]</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="34"/>
        <source>Station:</source>
        <translation>Stasjon:</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="87"/>
        <source>all stations</source>
        <translation>alle stasjoner</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="94"/>
        <source>x (horizontal) [%1]</source>
        <translation>x (horisontal) [%1]</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="95"/>
        <source>y (vertical) [%1]</source>
        <translation>y (vertikal) [%1]</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="107"/>
        <source> (filtered)</source>
        <translation> (filtrert)</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="107"/>
        <source> (direct)</source>
        <translation> (ufiltrert)</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="127"/>
        <source> keyphasor</source>
        <translation> keyphasor</translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="140"/>
        <source>Keyphasor</source>
        <translation>Keyphasor</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::PolarView</name>
    <message>
        <location filename="../src/views/PolarView.cpp" line="23"/>
        <source>Phase lag [deg]</source>
        <translation>Faseforsinkelse [grader]</translation>
    </message>
    <message>
        <location filename="../src/views/PolarView.cpp" line="39"/>
        <source>Amplitude [%1 0-pk]</source>
        <translation>Amplitude [%1 0-pk]</translation>
    </message>
    <message>
        <location filename="../src/views/PolarView.cpp" line="70"/>
        <source> speed</source>
        <translation> turtall</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ResidualMapView</name>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="25"/>
        <source>Axial position z [mm]</source>
        <translation>Aksial posisjon z [mm]</translation>
    </message>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="29"/>
        <source>Relative residual [-]</source>
        <translation>Relativ residual [-]</translation>
    </message>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="124"/>
        <source>Best position</source>
        <translation>Beste posisjon</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ShaftFrameRenderer</name>
    <message>
        <location filename="../src/views/ShaftFrameRenderer.cpp" line="66"/>
        <location filename="../src/views/ShaftFrameRenderer.cpp" line="106"/>
        <source>The 3D view could not be drawn: no OpenGL on this display</source>
        <translation>3D-visningen kunne ikke tegnes: ingen OpenGL på denne skjermen</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftFrameRenderer.cpp" line="102"/>
        <source>The 3D view could not be drawn at %1 x %2 pixels: the OpenGL driver did not return the image (tried twice)</source>
        <translation>3D-visningen kunne ikke tegnes med %1 x %2 piksler: OpenGL-driveren leverte ikke bildet (prøvd to ganger)</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ShaftView</name>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="33"/>
        <location filename="../src/views/ShaftView.cpp" line="246"/>
        <source>Play</source>
        <translation>Spill av</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="41"/>
        <source>Playback speed: cycles per second (harmonic) or recorded seconds per second (time)</source>
        <translation>Avspillingshastighet: perioder per sekund (harmonisk) eller innspilte sekunder per sekund (tid)</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="48"/>
        <source>Amplitude scale: drawn displacement / true displacement</source>
        <translation>Amplitudeskala: tegnet forskyvning / virkelig forskyvning</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="57"/>
        <source>Orbit trails</source>
        <translation>Banekurvespor</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="61"/>
        <source>Reset view</source>
        <translation>Tilbakestill visning</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="69"/>
        <source>Speed</source>
        <translation>Hastighet</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="71"/>
        <source>Scale</source>
        <translation>Skala</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="218"/>
        <source>The 3D view has no image to export (no OpenGL context?)</source>
        <translation>3D-visningen har ikke noe bilde å eksportere (ingen OpenGL-kontekst?)</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="219"/>
        <source>Cannot write %1: %2</source>
        <translation>Kan ikke skrive %1: %2</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="229"/>
        <source>   phase %1°</source>
        <translation>   fase %1°</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="234"/>
        <source>   t = %1 s</source>
        <translation>   t = %1 s</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="237"/>
        <source>   scale x%1</source>
        <translation>   skala x%1</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="246"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftRenderBackend.cpp" line="59"/>
        <source>%1 is not the 3D view&apos;s module</source>
        <translation>%1 er ikke 3D-visningens modul</translation>
    </message>
    <message>
        <location filename="../src/views/ShaftRenderBackend.cpp" line="63"/>
        <source>The 3D view cannot be shown: its module (VTK) was not found or did not load (%1).</source>
        <translation>3D-visningen kan ikke vises: modulen (VTK) ble ikke funnet eller kunne ikke lastes (%1).</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::SpectrumView</name>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="33"/>
        <location filename="../src/views/SpectrumView.cpp" line="134"/>
        <source>Frequency [Hz]</source>
        <translation>Frekvens [Hz]</translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="116"/>
        <source>Level [dB re 1 %1]</source>
        <translation>Nivå [dB re 1 %1]</translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="117"/>
        <source>Amplitude [%1 0-pk]</source>
        <translation>Amplitude [%1 0-pk]</translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="133"/>
        <source>Frequency [Hz] (negative: backward whirl, positive: forward)</source>
        <translation>Frekvens [Hz] (negativ: motløpende virvling, positiv: medløpende)</translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="201"/>
        <location filename="../src/views/SpectrumView.cpp" line="210"/>
        <source>%1x</source>
        <translation>%1x</translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="358"/>
        <source>Log amplitude</source>
        <translation>Logaritmisk amplitude</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::StripChartView</name>
    <message>
        <location filename="../src/views/StripChartView.cpp" line="22"/>
        <source>Time [s]</source>
        <translation>Tid [s]</translation>
    </message>
    <message>
        <location filename="../src/views/StripChartView.cpp" line="30"/>
        <source>%1 [%2]</source>
        <translation>%1 [%2]</translation>
    </message>
    <message>
        <location filename="../src/views/StripChartView.cpp" line="66"/>
        <source>%1 threshold</source>
        <translation>%1 terskel</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ThreadedShaftView</name>
    <message>
        <location filename="../src/views/ThreadedShaftView.cpp" line="71"/>
        <source>Left drag: turn; wheel: zoom; double-click: reset the view</source>
        <translation>Dra med venstre knapp: drei; hjul: zoom; dobbeltklikk: tilbakestill visningen</translation>
    </message>
    <message>
        <location filename="../src/views/ThreadedShaftView.cpp" line="162"/>
        <source>   scale x%1</source>
        <translation>   skala x%1</translation>
    </message>
    <message>
        <location filename="../src/views/ThreadedShaftView.cpp" line="432"/>
        <source>Preparing the 3D view: its first OpenGL render runs on a thread of its own (about a second with software OpenGL); the session goes on meanwhile.</source>
        <translation>Klargjør 3D-visningen: den første OpenGL-tegningen kjører i en egen tråd (omtrent ett sekund med programvare-OpenGL); økten fortsetter imens.</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::TimeTraceView</name>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="57"/>
        <location filename="../src/views/TimeTraceView.cpp" line="212"/>
        <source>Time [s]</source>
        <translation>Tid [s]</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="58"/>
        <location filename="../src/views/TimeTraceView.cpp" line="170"/>
        <source>Signal</source>
        <translation>Signal</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="103"/>
        <source>Displacement</source>
        <translation>Forskyvning</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="105"/>
        <source>Voltage</source>
        <translation>Spenning</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="108"/>
        <source>Acceleration</source>
        <translation>Akselerasjon</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="111"/>
        <source>Velocity</source>
        <translation>Hastighet</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="113"/>
        <source>Speed</source>
        <translation>Hastighet</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="115"/>
        <source>Force</source>
        <translation>Kraft</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="31"/>
        <source>Cursor A</source>
        <translation>Markør A</translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="31"/>
        <source>Cursor B</source>
        <translation>Markør B</translation>
    </message>
    <message>
        <source>Speed [rpm]</source>
        <translation type="vanished">Turtall [o/min]</translation>
    </message>
    <message>
        <source> [see legend]</source>
        <translation type="vanished"> [se tegnforklaring]</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::TornadoView</name>
    <message>
        <location filename="../src/views/TornadoView.cpp" line="51"/>
        <location filename="../src/views/TornadoView.cpp" line="109"/>
        <source>low</source>
        <translation>lav</translation>
    </message>
    <message>
        <location filename="../src/views/TornadoView.cpp" line="52"/>
        <location filename="../src/views/TornadoView.cpp" line="110"/>
        <source>high</source>
        <translation>høy</translation>
    </message>
</context>
<context>
    <name>rotortwin::views::WaterfallView</name>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="57"/>
        <source>Frequency [Hz]</source>
        <translation>Frekvens [Hz]</translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="72"/>
        <source>Source:</source>
        <translation>Kilde:</translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="108"/>
        <source>(unnamed)</source>
        <translation>(uten navn)</translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="219"/>
        <source>Colour: amplitude, 0 dB = %1 %2 0-pk, range %3 dB</source>
        <translation>Farge: amplitude, 0 dB = %1 %2 0-pk, område %3 dB</translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="223"/>
        <source>Offset spectra, largest peak = %1 %2 0-pk</source>
        <translation>Forskjøvne spektre, største topp = %1 %2 0-pk</translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="265"/>
        <source>Colour map</source>
        <translation>Fargekart</translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="266"/>
        <source>Offset lines</source>
        <translation>Forskjøvne linjer</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench</name>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="52"/>
        <location filename="../src/workbench/BalancingJob.cpp" line="73"/>
        <source>%1: no vector file given</source>
        <translation>%1: ingen vektorfil oppgitt</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="53"/>
        <source>Trial on plane 1</source>
        <translation>Prøvevekt i plan 1</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="53"/>
        <source>Trial on plane 2</source>
        <translation>Prøvevekt i plan 2</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="73"/>
        <source>Reference run</source>
        <translation>Referansekjøring</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="82"/>
        <source>from the calibration (%1)</source>
        <translation>fra kalibreringen (%1)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="84"/>
        <source>fitted from the trial runs (twin gain %1)</source>
        <translation>tilpasset fra prøvekjøringene (tvillingforsterkning %1)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="85"/>
        <source>as entered</source>
        <translation>som skrevet inn</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="87"/>
        <source>Angles are on the disk&apos;s hole scale, counted %1 from its 0 deg mark.</source>
        <translation>Vinklene er på skivens hullskala, regnet %1 fra 0°-merket.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="89"/>
        <source>against the rotation</source>
        <translation>mot rotasjonen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="90"/>
        <source>with the rotation</source>
        <translation>med rotasjonen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="91"/>
        <source>The keyphasor sees the 0 deg mark at %1 deg (model frame), %2.</source>
        <translation>Keyphasoren ser 0°-merket ved %1° (modellens referanse), %2.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="96"/>
        <source>Trial %1 on %2: %3 g at %4 mm, %5 deg, %6, %7.</source>
        <translation>Prøvevekt %1 på %2: %3 g ved %4 mm, %5°, %6, %7.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="100"/>
        <source>added</source>
        <translation>lagt til</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="100"/>
        <source>removed</source>
        <translation>fjernet</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="101"/>
        <source>left on for the correction</source>
        <translation>blir sittende for korreksjonen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="102"/>
        <source>taken off after its run</source>
        <translation>tas av etter kjøringen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="104"/>
        <source>The correction is added: screw the masses listed into the holes. To remove material instead, remove the same mass 180 deg away.</source>
        <translation>Korreksjonen legges til: skru de oppførte massene inn i hullene. For å fjerne materiale i stedet, fjern samme masse 180° unna.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="107"/>
        <source>Trial weights left on are part of the correction: do not take them off.</source>
        <translation>Prøvevekter som blir sittende er en del av korreksjonen: ikke ta dem av.</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::AttachedMeasurementLoader</name>
    <message>
        <location filename="../src/workbench/AttachedMeasurements.cpp" line="85"/>
        <source>%1 measured (%2)</source>
        <translation>%1 målt (%2)</translation>
    </message>
    <message>
        <location filename="../src/workbench/AttachedMeasurements.cpp" line="102"/>
        <source>%1: no run-up and no probe pair of this model in it</source>
        <translation>%1: verken oppkjøring eller sondepar fra denne modellen</translation>
    </message>
    <message>
        <location filename="../src/workbench/AttachedMeasurements.cpp" line="106"/>
        <source>%1 (%2 vectors: %3)</source>
        <translation>%1 (%2 vektorer: %3)</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::BalancingPanel</name>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="74"/>
        <source>Balancing</source>
        <translation>Balansering</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="78"/>
        <source>Method:</source>
        <translation>Metode:</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="81"/>
        <source>Trial runs (influence coefficients)</source>
        <translation>Prøvekjøringer (influenskoeffisienter)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="82"/>
        <source>Twin alone (no trial run)</source>
        <translation>Tvillingen alene (ingen prøvekjøring)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="83"/>
        <source>Twin and trial runs (hybrid)</source>
        <translation>Tvilling og prøvekjøringer (hybrid)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="84"/>
        <source>Calibration shipped with the model</source>
        <translation>Kalibrering levert med modellen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="89"/>
        <source>Steps at the rig</source>
        <translation>Trinn ved riggen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="91"/>
        <source>1. Reference run</source>
        <translation>1. Referansekjøring</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="92"/>
        <source>2. Trial weight on plane 1</source>
        <translation>2. Prøvevekt i plan 1</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="93"/>
        <source>3. Trial weight on plane 2</source>
        <translation>3. Prøvevekt i plan 2</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="94"/>
        <source>4. State to balance (empty: the reference run)</source>
        <translation>4. Tilstand som skal balanseres (tom: referansekjøringen)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="95"/>
        <source>Vector file</source>
        <translation>Vektorfil</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="96"/>
        <source>Run name starts with</source>
        <translation>Kjøringsnavn begynner med</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="97"/>
        <source>Trial mass</source>
        <translation>Prøvemasse</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="98"/>
        <source>Radius</source>
        <translation>Radius</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="99"/>
        <source>Angle (hole scale)</source>
        <translation>Vinkel (hullskala)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="105"/>
        <source>vector table (CSV)</source>
        <translation>vektortabell (CSV)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="107"/>
        <source>Browse...</source>
        <translation>Bla gjennom...</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="112"/>
        <source>all rows</source>
        <translation>alle rader</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="118"/>
        <source> g</source>
        <translation> g</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="120"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="221"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="121"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="151"/>
        <source> deg</source>
        <translation> grader</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="123"/>
        <source>removed, not added</source>
        <translation>fjernet, ikke lagt til</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="124"/>
        <source>left on</source>
        <translation>blir sittende</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="125"/>
        <source>The trial weight stays on the rotor for the next runs and the correction</source>
        <translation>Prøvevekten blir sittende på rotoren under de neste kjøringene og korreksjonen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="138"/>
        <source>Planes and angles</source>
        <translation>Plan og vinkler</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="143"/>
        <source>Plane 1 (disk):</source>
        <translation>Plan 1 (skive):</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="143"/>
        <source>Plane 2 (disk):</source>
        <translation>Plan 2 (skive):</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="145"/>
        <source>Single plane (plane 1 only)</source>
        <translation>Ett plan (bare plan 1)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="148"/>
        <source>against the rotation</source>
        <translation>mot rotasjonen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="149"/>
        <source>with the rotation</source>
        <translation>med rotasjonen</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="150"/>
        <source>Hole scale counts:</source>
        <translation>Hullskalaen teller:</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="152"/>
        <source>Where the keyphasor sees the hole scale&apos;s 0 deg mark, in the model&apos;s frame (from +x towards +y at the keyphasor pulse)</source>
        <translation>Der keyphasoren ser hullskalaens 0-gradersmerke, i modellens system (fra +x mot +y ved keyphasorpulsen)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="154"/>
        <source>Keyphasor offset:</source>
        <translation>Keyphasor-forskyvning:</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="155"/>
        <source>Fit sense and offset from the trial runs</source>
        <translation>Tilpass retning og forskyvning fra prøvekjøringene</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="161"/>
        <source>Probes and speeds used</source>
        <translation>Prober og turtall som brukes</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="166"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="264"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="827"/>
        <source>Probe</source>
        <translation>Probe</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="166"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="264"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="828"/>
        <source>Speed (rpm)</source>
        <translation>Turtall (o/min)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="166"/>
        <source>Use</source>
        <translation>Bruk</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="166"/>
        <source>Weight</source>
        <translation>Vekt</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="172"/>
        <source>Filled from the state&apos;s vectors after a run.</source>
        <translation>Fylles fra tilstandens vektorer etter en beregning.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="176"/>
        <source>Screws and holes</source>
        <translation>Skruer og hull</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="180"/>
        <source>Screw mass (g)</source>
        <translation>Skruemasse (g)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="193"/>
        <source>Add</source>
        <translation>Legg til</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="194"/>
        <source>Remove</source>
        <translation>Fjern</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="220"/>
        <source>Holes per disk:</source>
        <translation>Hull per skive:</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="222"/>
        <source>Hole radius:</source>
        <translation>Hullradius:</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="226"/>
        <source>Holes per plane at most:</source>
        <translation>Høyst hull per plan:</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="232"/>
        <source>Compute correction</source>
        <translation>Beregn korreksjon</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="234"/>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="250"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="795"/>
        <source>Plane</source>
        <translation>Plan</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="251"/>
        <source>Unbalance (g mm)</source>
        <translation>Ubalanse (g mm)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="252"/>
        <source>Angle (deg)</source>
        <translation>Vinkel (grader)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="253"/>
        <source>Correction</source>
        <translation>Korreksjon</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="254"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="798"/>
        <source>Screws (hole: mass)</source>
        <translation>Skruer (hull: masse)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="255"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="799"/>
        <source>Residual (g mm)</source>
        <translation>Rest (g mm)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="264"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="829"/>
        <source>1X now (um @ lag deg)</source>
        <translation>1X nå (um @ etterslep grader)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="264"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="830"/>
        <source>1X after (um @ lag deg)</source>
        <translation>1X etter (um @ etterslep grader)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="343"/>
        <source>Open a vector table</source>
        <translation>Åpne en vektortabell</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="343"/>
        <source>Vector tables (*.csv *.txt);;All files (*)</source>
        <translation>Vektortabeller (*.csv *.txt);;Alle filer (*)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="365"/>
        <source>Plane 1 and plane 2 are the same disk.</source>
        <translation>Plan 1 og plan 2 er samme skive.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="378"/>
        <source>Trial %1: the trial mass must be above 0 g.</source>
        <translation>Prøve %1: prøvemassen må være over 0 g.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="393"/>
        <source>Probes and speeds, row %1: the weight &apos;%2&apos; is not a number of 0 or more.</source>
        <translation>Prober og turtall, rad %1: vekten &apos;%2&apos; er ikke et tall på 0 eller mer.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="408"/>
        <source>Screw masses, row %1: &apos;%2&apos; is not a mass above 0 g.</source>
        <translation>Skruemasser, rad %1: &apos;%2&apos; er ikke en masse over 0 g.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="414"/>
        <source>Screw masses: enter at least one screw mass.</source>
        <translation>Skruemasser: skriv inn minst én skruemasse.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="425"/>
        <source>A computation is running.</source>
        <translation>En beregning pågår.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="439"/>
        <source>Computing...</source>
        <translation>Beregner...</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="457"/>
        <source>Cancelled; nothing changed.</source>
        <translation>Avbrutt; ingenting endret.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="467"/>
        <source>Done: %1 probe vectors, condition number %2.</source>
        <translation>Ferdig: %1 probevektorer, kondisjonstall %2.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="490"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="716"/>
        <source>%1: %2 g at %3 deg</source>
        <translation>%1: %2 g ved %3 grader</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="501"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="739"/>
        <source>%1 g mm at %2 deg</source>
        <translation>%1 g mm ved %2 grader</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="505"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="745"/>
        <source>nothing to mount</source>
        <translation>ingenting å montere</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="531"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="533"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="758"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="763"/>
        <source>%1 @ %2</source>
        <translation>%1 @ %2</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="569"/>
        <source>ISO 21940-11 at %1 rpm, rotor %2 kg: G %3 before (grade G %4), G %5 after the correction (grade G %6). The standard is for rotors with rigid behaviour: here an indication of the residual unbalance.</source>
        <translation>ISO 21940-11 ved %1 o/min, rotor %2 kg: G %3 før (klasse G %4), G %5 etter korreksjonen (klasse G %6). Standarden gjelder rotorer med stiv oppførsel: her en indikasjon på restubalansen.</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="578"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="706"/>
        <source>Bookkeeping: </source>
        <translation>Regnskap: </translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="775"/>
        <source>&lt;h2&gt;Balancing&lt;/h2&gt;</source>
        <translation>&lt;h2&gt;Balansering&lt;/h2&gt;</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="777"/>
        <source>&lt;p&gt;Method: %1. Frame: hole scale counted %2, keyphasor offset %3 deg (%4).&lt;/p&gt;</source>
        <translation>&lt;p&gt;Metode: %1. System: hullskala talt %2, keyphasor-forskyvning %3 grader (%4).&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="796"/>
        <source>Unbalance (g mm @ deg)</source>
        <translation>Ubalanse (g mm @ grader)</translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="797"/>
        <source>Correction (g mm @ deg)</source>
        <translation>Korreksjon (g mm @ grader)</translation>
    </message>
    <message>
        <source>%1: no vector file given</source>
        <translation type="vanished">%1: ingen vektorfil oppgitt</translation>
    </message>
    <message>
        <source>%1: %2 holds no 1X vector</source>
        <translation type="vanished">%1: %2 har ingen 1X-vektor</translation>
    </message>
    <message>
        <source>%1: no row of %2 has a run name starting with &apos;%3&apos;</source>
        <translation type="vanished">%1: ingen rad i %2 har et kjøringsnavn som begynner med &apos;%3&apos;</translation>
    </message>
    <message>
        <source>Choose the plane(s) to balance on.</source>
        <translation type="vanished">Velg planet (planene) det skal balanseres i.</translation>
    </message>
    <message>
        <source>Reference run</source>
        <translation type="vanished">Referansekjøring</translation>
    </message>
    <message>
        <source>State to balance</source>
        <translation type="vanished">Tilstand som skal balanseres</translation>
    </message>
    <message>
        <source>Trial on plane 1</source>
        <translation type="vanished">Prøve i plan 1</translation>
    </message>
    <message>
        <source>Trial on plane 2</source>
        <translation type="vanished">Prøve i plan 2</translation>
    </message>
    <message>
        <source>as entered</source>
        <translation type="vanished">som skrevet inn</translation>
    </message>
    <message>
        <source>No balancing calibration beside the model (%1): choose another method.</source>
        <translation type="vanished">Ingen balanseringskalibrering ved siden av modellen (%1): velg en annen metode.</translation>
    </message>
    <message>
        <source>from the calibration (%1)</source>
        <translation type="vanished">fra kalibreringen (%1)</translation>
    </message>
    <message>
        <source>fitted from the trial runs (twin gain %1)</source>
        <translation type="vanished">tilpasset fra prøvekjøringene (tvillingforsterkning %1)</translation>
    </message>
    <message>
        <source>The calibration has no plane &apos;%1&apos;.</source>
        <translation type="vanished">Kalibreringen har ikke planet &apos;%1&apos;.</translation>
    </message>
    <message>
        <source>No probe and speed of the measurement is in the calibration.</source>
        <translation type="vanished">Ingen probe og turtall fra målingen finnes i kalibreringen.</translation>
    </message>
    <message>
        <source>Angles are on the disk&apos;s hole scale, counted %1 from its 0 deg mark.</source>
        <translation type="vanished">Vinkler er på skivens hullskala, talt %1 fra 0-gradersmerket.</translation>
    </message>
    <message>
        <source>The keyphasor sees the 0 deg mark at %1 deg (model frame), %2.</source>
        <translation type="vanished">Keyphasoren ser 0-gradersmerket ved %1 grader (modellens system), %2.</translation>
    </message>
    <message>
        <source>Trial %1 on %2: %3 g at %4 mm, %5 deg, %6, %7.</source>
        <translation type="vanished">Prøve %1 på %2: %3 g ved %4 mm, %5 grader, %6, %7.</translation>
    </message>
    <message>
        <source>added</source>
        <translation type="vanished">lagt til</translation>
    </message>
    <message>
        <source>removed</source>
        <translation type="vanished">fjernet</translation>
    </message>
    <message>
        <source>left on for the correction</source>
        <translation type="vanished">blir sittende under korreksjonen</translation>
    </message>
    <message>
        <source>taken off after its run</source>
        <translation type="vanished">tatt av etter sin kjøring</translation>
    </message>
    <message>
        <source>The correction is added: screw the masses listed into the holes. To remove material instead, remove the same mass 180 deg away.</source>
        <translation type="vanished">Korreksjonen legges til: skru massene som er oppført inn i hullene. For å fjerne materiale i stedet, fjern samme masse 180 grader unna.</translation>
    </message>
    <message>
        <source>Trial weights left on are part of the correction: do not take them off.</source>
        <translation type="vanished">Prøvevekter som blir sittende er en del av korreksjonen: ikke ta dem av.</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ComparePanel</name>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="70"/>
        <source>Probe</source>
        <translation>Probe</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="71"/>
        <source>Measured 1x [%1 pk]</source>
        <translation>Målt 1x [%1 pk]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="72"/>
        <source>Model 1x [%1 pk]</source>
        <translation>Modell 1x [%1 pk]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="73"/>
        <source>Error [%]</source>
        <translation>Feil [%]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="74"/>
        <source>χ = X_true/X_model</source>
        <translation>χ = X_sann/X_modell</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="75"/>
        <source>Measured lag [°]</source>
        <translation>Målt faseforsinkelse [°]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="76"/>
        <source>Model lag [°]</source>
        <translation>Modellens faseforsinkelse [°]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="77"/>
        <source>Δ phase [°]</source>
        <translation>Δ fase [°]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="85"/>
        <source>Import a log with a keyphasor and probe channels to compare.</source>
        <translation>Importer en logg med keyphasor og probekanaler for å sammenligne.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="116"/>
        <source>Model: %1</source>
        <translation>Modell: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="121"/>
        <source>%1 at %2 rpm (%3 revolutions) against the model at the same speed</source>
        <translation>%1 ved %2 o/min (%3 omdreininger) mot modellen ved samme turtall</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="148"/>
        <source>Residual: model - measured, 1x amplitude [%]</source>
        <translation>Residual: modell - målt, 1x amplitude [%]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="149"/>
        <source>error %</source>
        <translation>feil %</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::CriticalSpeedTable</name>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="97"/>
        <source>Speed [rpm]</source>
        <translation>Turtall [o/min]</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="98"/>
        <source>Order</source>
        <translation>Orden</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="99"/>
        <source>Mode</source>
        <translation>Mode</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="100"/>
        <source>Whirl</source>
        <translation>Virvling</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="101"/>
        <source>Damping ratio ζ</source>
        <translation>Dempningsforhold ζ</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="102"/>
        <source>Frequency [Hz]</source>
        <translation>Frekvens [Hz]</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="103"/>
        <source>From</source>
        <translation>Fra</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="106"/>
        <source>&amp;Copy (tab-separated)</source>
        <translation>&amp;Kopier (tabulatorseparert)</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="107"/>
        <source>Click a header to sort; Ctrl+C copies the selected rows (all when none is selected)</source>
        <translation>Klikk på en overskrift for å sortere; Ctrl+C kopierer de valgte radene (alle når ingen er valgt)</translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="142"/>
        <source>mode %1</source>
        <translation>mode %1</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::DiagnosisPage</name>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="61"/>
        <source>&amp;Diagnose</source>
        <translation>&amp;Diagnostiser</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="68"/>
        <source>Bearing defects (envelope analysis)</source>
        <translation>Lagerfeil (omhyllingsanalyse)</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="93"/>
        <source> % of the twin (at least 2 µm)</source>
        <translation> % av tvillingen (minst 2 µm)</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="101"/>
        <source>Checked: the spectral rules also look for outer-race, inner-race, ball and cage defect lines of this bearing</source>
        <translation>Avkrysset: spektralreglene ser også etter linjer fra feil i ytterring, innerring, kule og bur i dette lageret</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="110"/>
        <source>Any length unit, the same for the element and the pitch diameter</source>
        <translation>Hvilken som helst lengdeenhet, den samme for rulleelement- og delesirkeldiameteren</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="116"/>
        <source>Rolling elements:</source>
        <translation>Rulleelementer:</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="117"/>
        <source>Element diameter:</source>
        <translation>Elementdiameter:</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="118"/>
        <source>Pitch diameter:</source>
        <translation>Delesirkeldiameter:</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="119"/>
        <source>Contact angle:</source>
        <translation>Kontaktvinkel:</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="123"/>
        <source> rpm</source>
        <translation> o/min</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="124"/>
        <source>from the keyphasor or the file</source>
        <translation>fra keyphasor eller filen</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="126"/>
        <source>Shaft speed for the spectral and bearing rules of a log without a keyphasor</source>
        <translation>Akselturtall for spektral- og lagerreglene for en logg uten keyphasor</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="130"/>
        <source>Residual threshold:</source>
        <translation>Residualterskel:</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="131"/>
        <source>Shaft speed:</source>
        <translation>Akselturtall:</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="132"/>
        <source>Spectral rules on:</source>
        <translation>Spektralregler på:</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="144"/>
        <source>Findings (residual monitor and spectral rules):</source>
        <translation>Funn (residualovervåking og spektralregler):</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="164"/>
        <source>every channel</source>
        <translation>alle kanaler</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="194"/>
        <source>Bearing defects: %1 (enter the geometry from the bearing&apos;s table, or uncheck the group).</source>
        <translation>Lagerfeil: %1 (skriv inn geometrien fra lagerets tabell, eller fjern avkryssingen).</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="239"/>
        <source>diagnosis</source>
        <translation>diagnose</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="257"/>
        <source>The diagnosis of &apos;%1&apos; finished after the log was changed to &apos;%2&apos;; it is not shown. Diagnose again.</source>
        <translation>Diagnosen av «%1» ble ferdig etter at loggen ble byttet til «%2»; den vises ikke. Diagnostiser på nytt.</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="293"/>
        <source>Diagnosis of &apos;%1&apos; at %2 rpm (speed: %3):</source>
        <translation>Diagnose av «%1» ved %2 o/min (turtall: %3):</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="299"/>
        <source>Finding</source>
        <translation>Funn</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="300"/>
        <source>Confidence</source>
        <translation>Konfidens</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="301"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="302"/>
        <source>Frequency [Hz]</source>
        <translation>Frekvens [Hz]</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="303"/>
        <source>Source</source>
        <translation>Kilde</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="304"/>
        <source>Evidence</source>
        <translation>Grunnlag</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="326"/>
        <source>No finding at %1 rpm: the log agrees with the twin within the thresholds and no spectral rule fired.</source>
        <translation>Ingen funn ved %1 o/min: loggen stemmer med tvillingen innenfor tersklene, og ingen spektralregel slo til.</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="333"/>
        <source>Probe</source>
        <translation>Probe</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="334"/>
        <source>Order</source>
        <translation>Orden</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="335"/>
        <source>Measured [µm]</source>
        <translation>Målt [µm]</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="336"/>
        <source>Twin [µm]</source>
        <translation>Tvilling [µm]</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="337"/>
        <source>Residual [µm]</source>
        <translation>Residual [µm]</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="338"/>
        <source>Threshold [µm]</source>
        <translation>Terskel [µm]</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="339"/>
        <source>Exceeded</source>
        <translation>Overskredet</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="351"/>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="351"/>
        <source>no</source>
        <translation>nei</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::FaultIdentificationPage</name>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="35"/>
        <source>disk %1</source>
        <translation>skive %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="38"/>
        <source>bearing %1</source>
        <translation>lager %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="39"/>
        <source>node %1</source>
        <translation>node %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="47"/>
        <source>unbalance</source>
        <translation>ubalanse</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="49"/>
        <source>force</source>
        <translation>kraft</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="51"/>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="116"/>
        <source>force and moment</source>
        <translation>kraft og moment</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="63"/>
        <source>%1 g mm</source>
        <translation>%1 g mm</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="201"/>
        <source>The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 µm): the 2x fit describes noise, not a fault.</source>
        <translation>Målt 2x (høyst %1 µm) er under 1 % av 1x (%2 µm): 2x-tilpasningen beskriver støy, ikke en feil.</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="94"/>
        <source>1x as an unbalance</source>
        <translation>1x som ubalanse</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="95"/>
        <source>2x as</source>
        <translation>2x som</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="97"/>
        <source>Monte Carlo baseline (thesis), samples per node:</source>
        <translation>Monte Carlo-referanse (avhandlingen), trekk per node:</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="99"/>
        <source>&amp;Identify</source>
        <translation>&amp;Identifiser</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="115"/>
        <source>force (e.g. misalignment)</source>
        <translation>kraft (f.eks. feilinnretting)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="175"/>
        <source>Check 1x, 2x or both.</source>
        <translation>Kryss av for 1x, 2x eller begge.</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="181"/>
        <source>fault identification</source>
        <translation>feilidentifikasjon</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="220"/>
        <source>Order</source>
        <translation>Orden</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="221"/>
        <source>Method</source>
        <translation>Metode</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="222"/>
        <source>Load</source>
        <translation>Last</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="223"/>
        <source>Best z [mm]</source>
        <translation>Beste z [mm]</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="224"/>
        <source>At</source>
        <translation>Ved</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="225"/>
        <source>Magnitude</source>
        <translation>Størrelse</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="226"/>
        <source>Angle / phase [deg]</source>
        <translation>Vinkel / fase [grader]</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="227"/>
        <source>Relative residual</source>
        <translation>Relativ residual</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="228"/>
        <source>Equations / evaluations</source>
        <translation>Ligninger / evalueringer</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="230"/>
        <source>Residual map at %1 rpm (%2)</source>
        <translation>Residualkart ved %1 o/min (%2)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="243"/>
        <source>Monte Carlo (thesis)</source>
        <translation>Monte Carlo (avhandlingen)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="243"/>
        <source>least squares</source>
        <translation>minste kvadraters metode</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="258"/>
        <source>%1x Monte Carlo (thesis)</source>
        <translation>%1x Monte Carlo (avhandlingen)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="259"/>
        <source>%1x least squares (%2)</source>
        <translation>%1x minste kvadrater (%2)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="268"/>
        <source> MC</source>
        <translation> MC</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::FaultsJobStrip</name>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="16"/>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="62"/>
        <source>Running %1 ...</source>
        <translation>Kjører %1 ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="71"/>
        <source>Done: %1 in %2 ms (CPU %3 ms).</source>
        <translation>Ferdig: %1 på %2 ms (CPU %3 ms).</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="81"/>
        <source>Failed: %1 (the message is shown on its page).</source>
        <translation>Mislyktes: %1 (meldingen vises på studiens side).</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="109"/>
        <source>Cancelling ...</source>
        <translation>Avbryter ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="122"/>
        <source>Cancelled: %1; nothing was changed.</source>
        <translation>Avbrutt: %1; ingenting ble endret.</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::FaultsPanel</name>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="34"/>
        <source>Load cases</source>
        <translation>Lasttilfeller</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="35"/>
        <source>Updating</source>
        <translation>Modelloppdatering</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="36"/>
        <source>Fault identification</source>
        <translation>Feilidentifikasjon</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="37"/>
        <source>Diagnosis</source>
        <translation>Diagnose</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="39"/>
        <source>The measured run the studies compare the model with (it needs probe channels and a keyphasor)</source>
        <translation>Den målte kjøringen som studiene sammenligner modellen med (den trenger probekanaler og en keyphasor)</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="42"/>
        <source>Measured log:</source>
        <translation>Målt logg:</translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="91"/>
        <source>A run produced by the twin itself, not a measurement</source>
        <translation>En kjøring laget av tvillingen selv, ikke en måling</translation>
    </message>
    <message>
        <source>Without a keyphasor a bearing diagnosis still runs: check &quot;Bearing defects&quot;, enter the bearing&apos;s geometry and the shaft speed, then Diagnose.</source>
        <translation type="vanished">Uten keyphasor kan en lagerdiagnose likevel kjøres: kryss av for «Lagerfeil», skriv inn lagerets geometri og akselturtallet, og velg Diagnostiser.</translation>
    </message>
    <message>
        <source>entered</source>
        <translation type="vanished">skrevet inn</translation>
    </message>
    <message>
        <source>file variable %1</source>
        <translation type="vanished">filvariabel %1</translation>
    </message>
    <message>
        <source>Shaft speed: log &apos;%1&apos; has no keyphasor and states no speed; enter the shaft speed in rpm.</source>
        <translation type="vanished">Akselturtall: loggen «%1» har ingen keyphasor og oppgir ikke turtallet; skriv inn akselturtallet i o/min.</translation>
    </message>
    <message>
        <source>Log &apos;%1&apos; has no sampled channel to diagnose.</source>
        <translation type="vanished">Loggen «%1» har ingen samplet kanal å diagnostisere.</translation>
    </message>
    <message>
        <source>bearing diagnosis</source>
        <translation type="vanished">lagerdiagnose</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ImportPanel</name>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="36"/>
        <source>&amp;Import</source>
        <translation>&amp;Importer</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="37"/>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="43"/>
        <source>Browse...</source>
        <translation>Bla gjennom...</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="44"/>
        <source>Choose or drop a log file (.csv .mat .lvm .uff .wav)</source>
        <translation>Velg eller slipp en loggfil (.csv .mat .lvm .uff .wav)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="47"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="48"/>
        <source>from file</source>
        <translation>fra filen</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="49"/>
        <source>Sample rate for files that do not state one</source>
        <translation>Samplingsfrekvens for filer som ikke oppgir den</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="55"/>
        <source>File:</source>
        <translation>Fil:</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="56"/>
        <source>Sample rate:</source>
        <translation>Samplingsrate:</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="58"/>
        <source>Channel</source>
        <translation>Kanal</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="59"/>
        <source>File unit</source>
        <translation>Enhet i filen</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="60"/>
        <source>Rate [Hz]</source>
        <translation>Frekvens [Hz]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="61"/>
        <source>Samples</source>
        <translation>Sampler</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="62"/>
        <source>Role</source>
        <translation>Rolle</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="63"/>
        <source>Probe</source>
        <translation>Probe</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="64"/>
        <source>Unit</source>
        <translation>Enhet</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="65"/>
        <source>Scale</source>
        <translation>Skala</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="78"/>
        <source>Stop reading the file; nothing is imported</source>
        <translation>Stopp lesingen av filen; ingenting importeres</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="113"/>
        <source>Choose a log</source>
        <translation>Velg en logg</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="115"/>
        <source>Rig logs (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;All files (*)</source>
        <translation>Rigglogger (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;Alle filer (*)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="172"/>
        <source>Reading %1 was cancelled; nothing was imported.</source>
        <translation>Lesingen av %1 ble avbrutt; ingenting ble importert.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="187"/>
        <source>Import of %1 cancelled; nothing was imported.</source>
        <translation>Importen av %1 ble avbrutt; ingenting ble importert.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="209"/>
        <source>no time series</source>
        <translation>ingen tidsserier</translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ImportPanel.cpp" line="211"/>
        <source>%n channel(s)</source>
        <translation>
            <numerusform>%n kanal</numerusform>
            <numerusform>%n kanaler</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ImportPanel.cpp" line="213"/>
        <source>%n spectrum/spectra (frequency data)</source>
        <translation>
            <numerusform>%n spektrum (frekvensdata)</numerusform>
            <numerusform>%n spektre (frekvensdata)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="239"/>
        <source>unused</source>
        <translation>ubrukt</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="240"/>
        <source>probe</source>
        <translation>probe</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="241"/>
        <source>keyphasor</source>
        <translation>keyphasor</translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="304"/>
        <source>Choose a file first.</source>
        <translation>Velg en fil først.</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::JobRunner</name>
    <message>
        <location filename="../src/workbench/JobRunner.cpp" line="101"/>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LivePanel</name>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="258"/>
        <source>Replay of a log</source>
        <translation>Avspilling av en logg</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="259"/>
        <source>MQTT stream</source>
        <translation>MQTT-strøm</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="260"/>
        <source>Sound card input</source>
        <translation>Lydkortinngang</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="261"/>
        <source>Source:</source>
        <translation>Kilde:</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="262"/>
        <source>From:</source>
        <translation>Fra:</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="263"/>
        <source>Record:</source>
        <translation>Opptak:</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="264"/>
        <source>Estimated unbalance</source>
        <translation>Estimert ubalanse</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="265"/>
        <source>Events</source>
        <translation>Hendelser</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="266"/>
        <source>Browse...</source>
        <translation>Bla gjennom...</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="267"/>
        <source> x real time</source>
        <translation> x sanntid</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="268"/>
        <source>Any log RotorTwin reads (CSV, MAT, LVM, UFF, WAV)</source>
        <translation>Enhver logg RotorTwin leser (CSV, MAT, LVM, UFF, WAV)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="270"/>
        <source>mqtt://HOST:PORT/TOPIC; blocks as described in docs/live-streaming.md</source>
        <translation>mqtt://VERT:PORT/EMNE; blokker som beskrevet i docs/live-streaming.md</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="271"/>
        <source> mm per full scale</source>
        <translation> mm per fullt utslag</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="273"/>
        <source>Channel 1 is the keyphasor; channels 2 and up are probes of this sensitivity</source>
        <translation>Kanal 1 er keyphasor; kanal 2 og oppover er prober med denne følsomheten</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="274"/>
        <source>to file</source>
        <translation>til fil</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="275"/>
        <source>learn healthy run for </source>
        <translation>lær frisk drift i </translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="276"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="277"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="278"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="279"/>
        <source>Holds the display; the session goes on and is still recorded</source>
        <translation>Holder visningen; økten fortsetter og tas fortsatt opp</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="280"/>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>Time traces</source>
        <translation>Tidsforløp</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>Orbits</source>
        <translation>Baner</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>Spectrum</source>
        <translation>Spektrum</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>Waterfall</source>
        <translation>Fossefallsdiagram</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source>Bode</source>
        <translation>Bode</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source>Residuals</source>
        <translation>Residualer</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source>3D shaft</source>
        <translation>3D-aksling</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source>Findings</source>
        <translation>Funn</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="286"/>
        <source>Not running</source>
        <translation>Kjører ikke</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="308"/>
        <location filename="../src/workbench/LivePanel.cpp" line="412"/>
        <source>No sound input device was found on this computer.</source>
        <translation>Ingen lydinngang ble funnet på denne datamaskinen.</translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/LivePanel.cpp" line="310"/>
        <source>%n sound input(s) found.</source>
        <translation>
            <numerusform>%n lydinngang funnet.</numerusform>
            <numerusform>%n lydinnganger funnet.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="373"/>
        <source>Name the file to record to, or untick Record.</source>
        <translation>Oppgi filen det skal tas opp til, eller fjern haken for opptak.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="386"/>
        <source>Name the log to replay.</source>
        <translation>Oppgi loggen som skal spilles av.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="456"/>
        <source>Starting...</source>
        <translation>Starter...</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="518"/>
        <source>(not estimated yet)</source>
        <translation>(ikke estimert ennå)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="540"/>
        <source>Stopped: %1</source>
        <translation>Stoppet: %1</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LiveSessionWorker</name>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="229"/>
        <source>%1 rpm, %2 revolutions, %3 blocks (%4 lost, %5 late), %6 stall(s)</source>
        <translation>%1 o/min, %2 omdreininger, %3 blokker (%4 tapt, %5 forsinket), %6 stopp</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="240"/>
        <source>Displacement</source>
        <translation>Forskyvning</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="258"/>
        <source>Waiting for samples</source>
        <translation>Venter på sampler</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="314"/>
        <source>Time [s]</source>
        <translation>Tid [s]</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="347"/>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="355"/>
        <source>%1 twin</source>
        <translation>%1 tvilling</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="358"/>
        <source>1X residual |measured - twin|</source>
        <translation>1X-avvik |målt - tvilling|</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="360"/>
        <source>Waiting for revolutions</source>
        <translation>Venter på omdreininger</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="415"/>
        <source>1X deflection at %1 rpm: measured at the probes, estimated at the disks and bearings, linear between</source>
        <translation>1X-utbøyning ved %1 o/min: målt ved probene, estimert ved skivene og lagrene, lineært mellom</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="418"/>
        <source>1X deflection at %1 rpm measured at the probes, linear between</source>
        <translation>1X-utbøyning ved %1 o/min målt ved probene, lineært mellom</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="460"/>
        <source>Building the tracking twin...</source>
        <translation>Bygger følgetvillingen...</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="478"/>
        <source>Tracking twin ready: it learns the healthy run for the first %1 s</source>
        <translation>Følgetvillingen er klar: den lærer frisk drift de første %1 s</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="471"/>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="481"/>
        <source>no tracking twin (%1)</source>
        <translation>ingen følgetvilling (%1)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="494"/>
        <source>Source: %1</source>
        <translation>Kilde: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="496"/>
        <source>Recording to %1</source>
        <translation>Tar opp til %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="504"/>
        <source>The session could not start: %1</source>
        <translation>Økten kunne ikke starte: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="521"/>
        <source>Recording stopped: %1</source>
        <translation>Opptaket stoppet: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="596"/>
        <source>Channel %1 is neither the keyphasor nor a displacement probe: shown nowhere</source>
        <translation>Kanal %1 er verken keyphasor eller forskyvningsprobe: vises ikke</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="679"/>
        <source>%1: %2 g mm at %3 deg (std %4 g mm)</source>
        <translation>%1: %2 g mm ved %3 grader (std.avvik %4 g mm)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="687"/>
        <source>%1 s: %2 at %3 (onset %4 s): %5</source>
        <translation>%1 s: %2 ved %3 (start %4 s): %5</translation>
    </message>
    <message>
        <source>tracking twin: %1</source>
        <translation type="vanished">følgetvilling: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="708"/>
        <source>Block at %1 s not processed: %2</source>
        <translation>Blokken ved %1 s ble ikke behandlet: %2</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LoadCasePage</name>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="42"/>
        <source>both bearings, kxx and kyy (k1 = k2)</source>
        <translation>begge lagre, kxx og kyy (k1 = k2)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="43"/>
        <source>bearing 1 (index 0) kxx</source>
        <translation>lager 1 (indeks 0) kxx</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="44"/>
        <source>bearing 2 (index 1) kxx</source>
        <translation>lager 2 (indeks 1) kxx</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="45"/>
        <source>bearing 1 (index 0) kyy</source>
        <translation>lager 1 (indeks 0) kyy</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="46"/>
        <source>bearing 2 (index 1) kyy</source>
        <translation>lager 2 (indeks 1) kyy</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="64"/>
        <source>&amp;Run study</source>
        <translation>&amp;Kjør studie</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="65"/>
        <source>Export CSV...</source>
        <translation>Eksporter CSV...</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="83"/>
        <location filename="../src/workbench/LoadCasePage.cpp" line="374"/>
        <source>Case</source>
        <translation>Tilfelle</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="83"/>
        <source>Parameter paths (comma-separated, scaled together)</source>
        <translation>Parameterstier (kommaseparert, skaleres sammen)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="83"/>
        <source>Description</source>
        <translation>Beskrivelse</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="90"/>
        <source>Checked cases are run; every path of a case is multiplied by the same increment</source>
        <translation>Avkryssede tilfeller kjøres; hver sti i et tilfelle multipliseres med samme trinnfaktor</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="94"/>
        <source>Any model parameter path, e.g. bearings/0/kxx_n_per_m, disks/*/mass_kg, materials/0/youngs_modulus_pa</source>
        <translation>Hvilken som helst parametersti i modellen, f.eks. bearings/0/kxx_n_per_m, disks/*/mass_kg, materials/0/youngs_modulus_pa</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="96"/>
        <source>Add case</source>
        <translation>Legg til tilfelle</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="97"/>
        <source>Remove case</source>
        <translation>Fjern tilfelle</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="98"/>
        <source>Thesis LC1–LC5</source>
        <translation>Avhandlingens LC1–LC5</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="99"/>
        <source>Factors on the nominal value, separated by commas</source>
        <translation>Faktorer på nominell verdi, atskilt med komma</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="100"/>
        <source>Selected log (1x at its measured speed)</source>
        <translation>Valgt logg (1x ved målt turtall)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="101"/>
        <source>Thesis digest, 20 Hz run (1200 rpm)</source>
        <translation>Avhandlingssammendraget, 20 Hz-kjøring (1200 o/min)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="102"/>
        <source>None (amplitudes only, at the speed below)</source>
        <translation>Ingen (bare amplituder, ved turtallet nedenfor)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="105"/>
        <source> rpm</source>
        <translation> o/min</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="108"/>
        <source>largest change (any probe)</source>
        <translation>største endring (hvilken som helst probe)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="119"/>
        <source>Increments:</source>
        <translation>Trinnfaktorer:</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="120"/>
        <source>Measured run:</source>
        <translation>Målt kjøring:</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="121"/>
        <source>Speed:</source>
        <translation>Turtall:</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="126"/>
        <source>Tornado for:</source>
        <translation>Tornadodiagram for:</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="154"/>
        <source>Case %1</source>
        <translation>Tilfelle %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="170"/>
        <source>Export load-case table</source>
        <translation>Eksporter lasttilfelletabell</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="170"/>
        <source>CSV table (*.csv)</source>
        <translation>CSV-tabell (*.csv)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="179"/>
        <source>Table written to %1.</source>
        <translation>Tabellen er skrevet til %1.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="267"/>
        <source>Case &apos;%1&apos; has no parameter path.</source>
        <translation>Tilfellet «%1» har ingen parametersti.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="274"/>
        <source>No load case is checked.</source>
        <translation>Ingen lasttilfeller er avkrysset.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="284"/>
        <source>Increment &apos;%1&apos; is not a positive number.</source>
        <translation>Trinnfaktoren «%1» er ikke et positivt tall.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="291"/>
        <source>No increment given (e.g. 1.05, 1.10, ... 1.30).</source>
        <translation>Ingen trinnfaktor oppgitt (f.eks. 1.05, 1.10, ... 1.30).</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="305"/>
        <source>The model has no probes: the study reports the 1x amplitude at each probe (add probes in the Model panel).</source>
        <translation>Modellen har ingen prober: studien rapporterer 1x-amplituden ved hver probe (legg til prober i Modell-panelet).</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="309"/>
        <source>The model has no unbalance: the study scales the model&apos;s unbalance response (add one in the Model panel).</source>
        <translation>Modellen har ingen ubalanse: studien skalerer modellens ubalanserespons (legg til en i Modell-panelet).</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="342"/>
        <source>load-case study</source>
        <translation>lasttilfellestudie</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="374"/>
        <source>Factor</source>
        <translation>Faktor</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="378"/>
        <source>%1 [µm]</source>
        <translation>%1 [µm]</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="380"/>
        <source>%1 error [%]</source>
        <translation>%1 feil [%]</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="390"/>
        <source>baseline</source>
        <translation>referanse</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="435"/>
        <source>Change of 1x amplitude</source>
        <translation>Endring i 1x-amplitude</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="436"/>
        <source>Sensitivity at %1 rpm (probe with the largest change)</source>
        <translation>Følsomhet ved %1 o/min (proben med størst endring)</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="438"/>
        <source>Sensitivity at %1 rpm, probe %2</source>
        <translation>Følsomhet ved %1 o/min, probe %2</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="474"/>
        <source>No load-case result to export: run the study first.</source>
        <translation>Ingen lasttilfelleresultater å eksportere: kjør studien først.</translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="481"/>
        <location filename="../src/workbench/LoadCasePage.cpp" line="488"/>
        <source>Cannot write %1: %2</source>
        <translation>Kan ikke skrive %1: %2</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::MainWindow</name>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="94"/>
        <source>%1 model + runout (live)</source>
        <translation>%1 modell + kast (direkte)</translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ModelViewData.cpp" line="185"/>
        <source>%1/%2 measured 1x at %3 rpm (%4, %n acquisition(s))</source>
        <translation>
            <numerusform>%1/%2 målt 1x ved %3 o/min (%4, %n opptak)</numerusform>
            <numerusform>%1/%2 målt 1x ved %3 o/min (%4, %n opptak)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1340"/>
        <source>Measurement not shown: %1</source>
        <translation>Måling ikke vist: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1346"/>
        <source>Measured beside the model: %1</source>
        <translation>Målt ved siden av modellen: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="760"/>
        <source>Balancing</source>
        <translation>Balansering</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="776"/>
        <source>&amp;Balancing...</source>
        <translation>&amp;Balansering...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="404"/>
        <source>&lt;model as opened&gt;</source>
        <translation>&lt;modellen som åpnet&gt;</translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisReactions.cpp" line="37"/>
        <source>Live</source>
        <translation>Direkte</translation>
    </message>
    <message>
        <location filename="../src/workbench/MenuReactions.cpp" line="76"/>
        <source>About RotorTwin</source>
        <translation>Om RotorTwin</translation>
    </message>
    <message>
        <location filename="../src/workbench/MenuReactions.cpp" line="77"/>
        <source>&lt;b&gt;RotorTwin&lt;/b&gt; %1&lt;br&gt;Digital-twin workbench for rotor test rigs (Bently Nevada RK 4).&lt;br&gt;GPL-3.0-or-later.</source>
        <translation>&lt;b&gt;RotorTwin&lt;/b&gt; %1&lt;br&gt;Digital tvilling-arbeidsbenk for rotorrigger (Bently Nevada RK 4).&lt;br&gt;GPL-3.0-or-later.</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="746"/>
        <source>&amp;File</source>
        <translation>&amp;Fil</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="747"/>
        <source>&amp;Edit</source>
        <translation>R&amp;ediger</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="748"/>
        <source>&amp;View</source>
        <translation>&amp;Vis</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="749"/>
        <source>&amp;Analysis</source>
        <translation>&amp;Analyse</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="750"/>
        <source>&amp;Help</source>
        <translation>&amp;Hjelp</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="751"/>
        <source>Open &amp;recent</source>
        <translation>Åpne &amp;nylige</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="752"/>
        <source>Time traces</source>
        <translation>Tidsforløp</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="752"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1380"/>
        <source>Orbits</source>
        <translation>Baner</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="752"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1381"/>
        <source>Spectrum</source>
        <translation>Spektrum</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="753"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1379"/>
        <source>Bode</source>
        <translation>Bode</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="753"/>
        <source>Polar</source>
        <translation>Polar</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="753"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1382"/>
        <source>Campbell</source>
        <translation>Campbell</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="754"/>
        <source>Waterfall</source>
        <translation>Fossefallsdiagram</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="754"/>
        <source>Mode shapes</source>
        <translation>Svingeformer</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="754"/>
        <source>3D shaft</source>
        <translation>3D-aksling</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="757"/>
        <source>Import</source>
        <translation>Import</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="757"/>
        <source>Modal identification</source>
        <translation>Modalidentifikasjon</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="758"/>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="758"/>
        <source>Simulation</source>
        <translation>Simulering</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="759"/>
        <source>Compare</source>
        <translation>Sammenligning</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="759"/>
        <source>History</source>
        <translation>Historikk</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="760"/>
        <source>Faults</source>
        <translation>Feilstudier</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="764"/>
        <source>&amp;Open model...</source>
        <translation>Åpne &amp;modell...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="765"/>
        <source>&amp;Open project or model...</source>
        <translation>&amp;Åpne prosjekt eller modell...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="766"/>
        <source>&amp;Import log...</source>
        <translation>&amp;Importer logg...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="767"/>
        <source>&amp;Save project</source>
        <translation>&amp;Lagre prosjekt</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="768"/>
        <source>Save project &amp;as...</source>
        <translation>Lagre prosjekt &amp;som...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="769"/>
        <source>Export &amp;report (HTML/PDF)...</source>
        <translation>Eksporter &amp;rapport (HTML/PDF)...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="770"/>
        <source>&amp;Export current view (PNG/SVG/CSV)...</source>
        <translation>&amp;Eksporter gjeldende visning (PNG/SVG/CSV)...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="771"/>
        <source>&amp;Quit</source>
        <translation>&amp;Avslutt</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="772"/>
        <source>&amp;Settings...</source>
        <translation>&amp;Innstillinger...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="773"/>
        <source>&amp;Run analysis</source>
        <translation>&amp;Kjør analyse</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="774"/>
        <source>&amp;Cancel analysis</source>
        <translation>&amp;Avbryt analyse</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="775"/>
        <source>&amp;Fault studies...</source>
        <translation>&amp;Feilstudier...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="777"/>
        <source>&amp;Live...</source>
        <translation>&amp;Direkte...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="778"/>
        <source>&amp;About RotorTwin</source>
        <translation>&amp;Om RotorTwin</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="789"/>
        <source>Show %1</source>
        <translation>Vis %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="793"/>
        <source>Units: displacement %1 pk, speed rpm, frequency Hz, stiffness N/m, damping N s/m</source>
        <translation>Enheter: forskyvning %1 pk, turtall o/min, frekvens Hz, stivhet N/m, demping N s/m</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="811"/>
        <source>untitled</source>
        <translation>uten navn</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="816"/>
        <source>Model: %1, L = %2 m, %3 disks, %4 bearings, %5 probes</source>
        <translation>Modell: %1, L = %2 m, %3 skiver, %4 lagre, %5 prober</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="166"/>
        <source>Opening %1 ...</source>
        <translation>Åpner %1 ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="168"/>
        <source>Opening %1 was cancelled; the model shown is unchanged.</source>
        <translation>Åpningen av %1 ble avbrutt; modellen som vises er uendret.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="169"/>
        <source>Cannot open model</source>
        <translation>Kan ikke åpne modellen</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="186"/>
        <source>Opening %1 and its logs ...</source>
        <translation>Åpner %1 og loggene ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="188"/>
        <source>Opening %1 was cancelled; the project shown is unchanged.</source>
        <translation>Åpningen av %1 ble avbrutt; prosjektet som vises er uendret.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="203"/>
        <source>Logs not loaded: %1</source>
        <translation>Logger som ikke ble lastet: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="220"/>
        <source>Saving %1 ...</source>
        <translation>Lagrer %1 ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="226"/>
        <source>Saving was cancelled; %1 is as it was before.</source>
        <translation>Lagringen ble avbrutt; %1 er som før.</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="860"/>
        <source>Reading %1</source>
        <translation>Leser %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="866"/>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="889"/>
        <source>Reading %1 was cancelled; nothing was imported.</source>
        <translation>Lesingen av %1 ble avbrutt; ingenting ble importert.</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="968"/>
        <source>Reading the autosaved project ...</source>
        <translation>Leser det autolagrede prosjektet ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="975"/>
        <source>Recovery cancelled; it is offered again at the next start</source>
        <translation>Gjenopprettingen ble avbrutt; den tilbys igjen ved neste oppstart</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="997"/>
        <source>Logs not found: %1</source>
        <translation>Fant ikke logger: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1006"/>
        <source>Recovered the autosaved project; %1 was not opened over it</source>
        <translation>Det autolagrede prosjektet ble gjenopprettet; %1 ble ikke åpnet over det</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1098"/>
        <source>3D view: %1</source>
        <translation>3D-visning: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1218"/>
        <source>No log yet: File &gt; Import log... (Ctrl+I), or drop a file here.</source>
        <translation>Ingen logg ennå: Fil &gt; Importer logg... (Ctrl+I), eller slipp en fil her.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="69"/>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV data (*.csv)</source>
        <translation>PNG-bilde (*.png);;SVG-bilde (*.svg);;PDF-dokument (*.pdf);;CSV-data (*.csv)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="189"/>
        <source>Cannot open project</source>
        <translation>Kan ikke åpne prosjektet</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="227"/>
        <source>Cannot save project</source>
        <translation>Kan ikke lagre prosjektet</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="234"/>
        <source>Saved %1</source>
        <translation>Lagret %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="894"/>
        <source>Cannot import log</source>
        <translation>Kan ikke importere loggen</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="953"/>
        <source>Recover unsaved work?</source>
        <translation>Gjenopprette ulagret arbeid?</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="954"/>
        <source>RotorTwin did not close normally. Recover the project as it was at the last autosave (%1)?</source>
        <translation>RotorTwin ble ikke avsluttet normalt. Gjenopprette prosjektet slik det var ved siste autolagring (%1)?</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="999"/>
        <source>Recovered the autosaved project</source>
        <translation>Gjenopprettet det autolagrede prosjektet</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="978"/>
        <source>Recovery failed</source>
        <translation>Gjenoppretting mislyktes</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1198"/>
        <source>Model: %1</source>
        <translation>Modell: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1200"/>
        <source>Model response %1 ms</source>
        <translation>Modellrespons %1 ms</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="114"/>
        <source>Signal</source>
        <translation>Signal</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="118"/>
        <source> (simulated)</source>
        <translation> (simulert)</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="167"/>
        <source>%1 measured%2</source>
        <translation>%1 målt%2</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="216"/>
        <source>%1/%2 measured%3</source>
        <translation>%1/%2 målt%3</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="430"/>
        <source>shaft speed</source>
        <translation>akselturtall</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="434"/>
        <source>reference speed</source>
        <translation>referanseturtall</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="85"/>
        <source>%1 model (live)</source>
        <translation>%1 modell (direkte)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="140"/>
        <source>%1 measured</source>
        <translation>%1 målt</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="166"/>
        <source>%1/%2 model 1x (live)</source>
        <translation>%1/%2 modell 1x (direkte)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="218"/>
        <source>Operating deflection at %1 rpm</source>
        <translation>Driftsutbøyning ved %1 o/min</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="224"/>
        <source>1x unbalance response</source>
        <translation>1x ubalanserespons</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="238"/>
        <source>normalised</source>
        <translation>normalisert</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="240"/>
        <source>Modes at %1 rpm</source>
        <translation>Moder ved %1 o/min</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="249"/>
        <source>mode %1: %2 Hz %3</source>
        <translation>mode %1: %2 Hz %3</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="420"/>
        <source>crack open fraction</source>
        <translation>sprekkens åpne andel</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1088"/>
        <source>1x operating deflection at %1 rpm</source>
        <translation>1x driftsutbøyning ved %1 o/min</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="309"/>
        <source>mode %1 %2 (live)</source>
        <translation>mode %1 %2 (direkte)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="352"/>
        <source>live model</source>
        <translation>direkte modell</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1361"/>
        <source>%1 has no keyphasor: import a log with a keyphasor and probe channels to compare.</source>
        <translation>%1 har ingen keyphasor: importer en logg med keyphasor og probekanaler for å sammenligne.</translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1362"/>
        <source>No log</source>
        <translation>Ingen logg</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="244"/>
        <source>Unsaved changes</source>
        <translation>Ulagrede endringer</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="245"/>
        <source>The project has unsaved changes. Save them?</source>
        <translation>Prosjektet har ulagrede endringer. Lagre dem?</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="113"/>
        <source>Open a rotor model</source>
        <translation>Åpne en rotormodell</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="115"/>
        <source>Rotor models (*.rotor.json)</source>
        <translation>Rotormodeller (*.rotor.json)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="123"/>
        <source>Open</source>
        <translation>Åpne</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="125"/>
        <source>Projects and models (*.rotortwin.json *.rotor.json);;All files (*)</source>
        <translation>Prosjekter og modeller (*.rotortwin.json *.rotor.json);;Alle filer (*)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="284"/>
        <source>Save project</source>
        <translation>Lagre prosjekt</translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="286"/>
        <source>RotorTwin projects (*.rotortwin.json)</source>
        <translation>RotorTwin-prosjekter (*.rotortwin.json)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="33"/>
        <source>Export report</source>
        <translation>Eksporter rapport</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="33"/>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation>PDF (*.pdf);;HTML (*.html)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="38"/>
        <source>Report</source>
        <translation>Rapport</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="40"/>
        <source>Report written to %1</source>
        <translation>Rapport skrevet til %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="57"/>
        <source>Export 3D view</source>
        <translation>Eksporter 3D-visning</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="57"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-bilde (*.png)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="59"/>
        <location filename="../src/workbench/ExportReactions.cpp" line="82"/>
        <source>Export</source>
        <translation>Eksport</translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="67"/>
        <source>Export view</source>
        <translation>Eksporter visning</translation>
    </message>
    <message>
        <source>PNG image (*.png);;SVG image (*.svg);;CSV data (*.csv)</source>
        <translation type="vanished">PNG-bilde (*.png);;SVG-bilde (*.svg);;CSV-data (*.csv)</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ModalPanel</name>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="89"/>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="108"/>
        <source>automatic (what the data supports best)</source>
        <translation>automatisk (det dataene best gir)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="111"/>
        <source>LSCF</source>
        <translation>LSCF</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="112"/>
        <source>log decrement (a decay)</source>
        <translation>logaritmisk dekrement (en utsvingning)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="113"/>
        <source>damped sine fit (a decay)</source>
        <translation>dempet sinustilpasning (en utsvingning)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="156"/>
        <source>Method:</source>
        <translation>Metode:</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="220"/>
        <source>Identification cancelled; nothing was changed.</source>
        <translation>Identifikasjonen ble avbrutt; ingenting ble endret.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="263"/>
        <source>This log has no channel to identify.</source>
        <translation>Denne loggen har ingen kanal å identifisere.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="272"/>
        <source>Identifying %1 ...</source>
        <translation>Identifiserer %1 ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="408"/>
        <source>Stabilisation diagram: choose the method LSCF</source>
        <translation>Stabiliseringsdiagram: velg metoden LSCF</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="415"/>
        <source>No mode found in the band.</source>
        <translation>Ingen svingeform funnet i båndet.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="44"/>
        <location filename="../src/workbench/ModalPanel.cpp" line="110"/>
        <source>peak</source>
        <translation>topp</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="50"/>
        <source>damped sine fit</source>
        <translation>dempet sinustilpasning</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="86"/>
        <source>also damping</source>
        <translation>også demping</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="88"/>
        <source>&amp;Identify</source>
        <translation>&amp;Identifiser</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="90"/>
        <source>&amp;Accept into model</source>
        <translation>&amp;Godta i modellen</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="103"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="124"/>
        <source> kg</source>
        <translation> kg</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="125"/>
        <source>Mass for k = (2π fn)² m and c = 2 m ζ (2π fn); an equivalent value</source>
        <translation>Masse for k = (2π fn)² m og c = 2 m ζ (2π fn); en ekvivalent verdi</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="135"/>
        <source>Checked: the bearing&apos;s damping c = 2 m ζ ωn is set too; unchecked: only its stiffness k = m ωn²</source>
        <translation>Avkrysset: lagerets demping c = 2 m ζ ωn settes også; ikke avkrysset: bare stivheten k = m ωn²</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>Method</source>
        <translation>Metode</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>fn [Hz]</source>
        <translation>fn [Hz]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>ζ</source>
        <translation>ζ</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>k [N/m]</source>
        <translation>k [N/m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>c [N s/m]</source>
        <translation>c [N s/m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="149"/>
        <source>Hammer test log:</source>
        <translation>Hammertest-logg:</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="150"/>
        <source>Channel:</source>
        <translation>Kanal:</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="155"/>
        <source>Band:</source>
        <translation>Bånd:</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="157"/>
        <source>Mass:</source>
        <translation>Masse:</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="162"/>
        <source>Into bearing:</source>
        <translation>Inn i lager:</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="204"/>
        <source>(project only)</source>
        <translation>(bare prosjektet)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="257"/>
        <source>Import a hammer-test log first.</source>
        <translation>Importer en hammertest-logg først.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="337"/>
        <source>Decay</source>
        <translation>Utsvingning</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="46"/>
        <location filename="../src/workbench/ModalPanel.cpp" line="109"/>
        <source>peak + half power</source>
        <translation>topp + halv effekt</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="48"/>
        <source>log decrement</source>
        <translation>logaritmisk dekrement</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="370"/>
        <source>Stabilisation diagram (LSCF)</source>
        <translation>Stabiliseringsdiagram (LSCF)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="372"/>
        <source>stable</source>
        <translation>stabil</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="376"/>
        <source>not stable</source>
        <translation>ikke stabil</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="392"/>
        <source>Frequency [Hz]</source>
        <translation>Frekvens [Hz]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="395"/>
        <source>Model order</source>
        <translation>Modellorden</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="52"/>
        <source>LSCF stable pole</source>
        <translation>stabil LSCF-pol</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="406"/>
        <source>Stabilisation diagram: needs complex data (a decay or an FRF); this spectrum is magnitude only</source>
        <translation>Stabiliseringsdiagram: trenger komplekse data (en utsvingning eller en FRF); dette spekteret har bare amplitude</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="295"/>
        <source>Identification failed: %1</source>
        <translation>Identifikasjon mislyktes: %1</translation>
    </message>
    <message>
        <source>No peak found in the band.</source>
        <translation type="vanished">Ingen topp funnet i båndet.</translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ModalPanel.cpp" line="416"/>
        <source>%n result(s); select one and accept it.</source>
        <translation>
            <numerusform>%n resultat; velg det og godta det.</numerusform>
            <numerusform>%n resultater; velg ett og godta det.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="440"/>
        <source>No equivalent stiffness and damping: %1</source>
        <translation>Ingen ekvivalent stivhet og demping: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="464"/>
        <source>Select a result to accept.</source>
        <translation>Velg et resultat å godta.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="508"/>
        <source>Identified %1 = %2 N/m and %3 = %4 N s/m into %5</source>
        <translation>Identifisert %1 = %2 N/m og %3 = %4 N s/m i %5</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="514"/>
        <source>Identified %1 = %2 N/m into %3</source>
        <translation>Identifisert %1 = %2 N/m inn i %3</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="521"/>
        <source>Rejected: %1</source>
        <translation>Avvist: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="526"/>
        <source> This result has no damping ratio: the damping was left as it was.</source>
        <translation> Dette resultatet har ikke noe dempningsforhold: dempingen ble stående som den var.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="528"/>
        <source> The damping was left as it was.</source>
        <translation> Dempingen ble stående som den var.</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="530"/>
        <source>Accepted fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.</source>
        <translation>Godtok fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ModelEditorPanel</name>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Shaft</source>
        <translation>Aksling</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Disks</source>
        <translation>Skiver</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Bearings</source>
        <translation>Lagre</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Probes</source>
        <translation>Prober</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Unbalances</source>
        <translation>Ubalanser</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="82"/>
        <source>Add</source>
        <translation>Legg til</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="83"/>
        <source>Remove</source>
        <translation>Fjern</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="208"/>
        <source>Length [m]</source>
        <translation>Lengde [m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="209"/>
        <source>Outer Ø start [m]</source>
        <translation>Ytre Ø start [m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="210"/>
        <source>Outer Ø end [m]</source>
        <translation>Ytre Ø slutt [m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="211"/>
        <source>Inner Ø start [m]</source>
        <translation>Indre Ø start [m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="212"/>
        <source>Inner Ø end [m]</source>
        <translation>Indre Ø slutt [m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="213"/>
        <source>Material</source>
        <translation>Materiale</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="230"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="245"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="261"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="266"/>
        <source>Name</source>
        <translation>Navn</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="231"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="246"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="262"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="267"/>
        <source>Position [m]</source>
        <translation>Posisjon [m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="232"/>
        <source>Mass [kg]</source>
        <translation>Masse [kg]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="233"/>
        <source>Ip [kg m²]</source>
        <translation>Ip [kg m²]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="234"/>
        <source>Id [kg m²]</source>
        <translation>Id [kg m²]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="263"/>
        <source>Angle [°]</source>
        <translation>Vinkel [°]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="268"/>
        <source>m e [kg m]</source>
        <translation>m e [kg m]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="269"/>
        <source>Phase [°]</source>
        <translation>Fase [°]</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="342"/>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation>%1: «%2» er ikke et tall</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="347"/>
        <source>Set %1 of %2 %3</source>
        <translation>Sett %1 i %2 %3</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="356"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="407"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="438"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="520"/>
        <source>Rejected: </source>
        <translation>Avvist: </translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="404"/>
        <source>Add to %1</source>
        <translation>Legg til i %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="435"/>
        <source>Remove from %1</source>
        <translation>Fjern fra %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="481"/>
        <source>No bearing to tune</source>
        <translation>Ingen lagre å justere</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="487"/>
        <source>Live tuning: bearing &quot;%1&quot;%2</source>
        <translation>Direkte justering: lager «%1»%2</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="489"/>
        <source> (tabulated: the whole table scales)</source>
        <translation> (tabulert: hele tabellen skaleres)</translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="515"/>
        <source>Tune %1 of %2</source>
        <translation>Juster %1 i %2</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::RotorSchematicWidget</name>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="37"/>
        <source>Click a section, disk, bearing, probe or unbalance to edit it</source>
        <translation>Klikk på en seksjon, skive, lager, probe eller ubalanse for å redigere den</translation>
    </message>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="185"/>
        <source>No shaft sections</source>
        <translation>Ingen akslingsseksjoner</translation>
    </message>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="280"/>
        <source>%1 nodes, L = %2 m</source>
        <translation>%1 noder, L = %2 m</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::SimulationPanel</name>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="52"/>
        <source>&amp;Run</source>
        <translation>&amp;Kjør</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="53"/>
        <source>Cancel</source>
        <translation>Avbryt</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="73"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="96"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="97"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="98"/>
        <source> rpm</source>
        <translation> o/min</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="85"/>
        <source>Constant speed</source>
        <translation>Konstant turtall</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="86"/>
        <source>Ramp</source>
        <translation>Rampe</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="99"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="103"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="101"/>
        <source> N m s/rad</source>
        <translation> N m s/rad</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="102"/>
        <source> N m/rad</source>
        <translation> N m/rad</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="104"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="117"/>
        <source>Proportional gain of the motor speed controller; Kp = Ki = 0 designs both from the drive inertia for a 2 Hz closed loop</source>
        <translation>Proporsjonal forsterkning i motorens turtallsregulator; Kp = Ki = 0 dimensjonerer begge fra drivlinjens treghet for en lukket sløyfe på 2 Hz</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="132"/>
        <source>Double-click to rename; checked runs are drawn in the views</source>
        <translation>Dobbeltklikk for å gi nytt navn; avkryssede kjøringer tegnes i visningene</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="133"/>
        <source>Remove run</source>
        <translation>Fjern kjøring</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="54"/>
        <source>Open run...</source>
        <translation>Åpne kjøring...</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="55"/>
        <source>Export run...</source>
        <translation>Eksporter kjøring...</translation>
    </message>
    <message>
        <source>Add a run from a run document: the JSON answer of rotortwin-cli modal, campbell, critical-speeds, unbalance or simulate --speed-control, or a run exported here</source>
        <translation type="vanished">Legg til en kjøring fra et kjøringsdokument: JSON-svaret fra rotortwin-cli modal, campbell, critical-speeds, unbalance eller simulate --speed-control, eller en kjøring eksportert her</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="180"/>
        <source>Save the selected run as a run document, which rotortwin-cli and other projects read</source>
        <translation>Lagre den valgte kjøringen som et kjøringsdokument, som rotortwin-cli og andre prosjekter leser</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="221"/>
        <source>Open a run</source>
        <translation>Åpne en kjøring</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="221"/>
        <source>Run documents (*.json);;All files (*)</source>
        <translation>Kjøringsdokumenter (*.json);;Alle filer (*)</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="233"/>
        <source>Select the run to export in the list.</source>
        <translation>Velg kjøringen som skal eksporteres, i listen.</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="237"/>
        <source>Export run</source>
        <translation>Eksporter kjøring</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="237"/>
        <source>Run documents (*.json)</source>
        <translation>Kjøringsdokumenter (*.json)</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="402"/>
        <source>Reading %1 ...</source>
        <translation>Leser %1 ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="407"/>
        <source>Run not opened: %1</source>
        <translation>Kjøringen ble ikke åpnet: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="411"/>
        <source>Opened %1 as a run.</source>
        <translation>Åpnet %1 som en kjøring.</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="423"/>
        <source>Writing %1 ...</source>
        <translation>Skriver %1 ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="437"/>
        <source>Run not exported: %1</source>
        <translation>Kjøringen ble ikke eksportert: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="440"/>
        <source>Exported %1 to %2.</source>
        <translation>Eksporterte %1 til %2.</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="139"/>
        <source>Analysis:</source>
        <translation>Analyse:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="48"/>
        <source>Rotor weight as a load</source>
        <translation>Rotorens vekt som last</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="49"/>
        <source>Breathing crack</source>
        <translation>Pustende sprekk</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="105"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="121"/>
        <source>Adds the weight -g M (g = 9.80665 m/s^2, along -y) as a constant load: the shaft sags and the probes read the static deflection</source>
        <translation>Legger til vekten -g M (g = 9,80665 m/s^2, langs -y) som en konstant last: akslingen bøyer seg ned og probene leser den statiske nedbøyningen</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="124"/>
        <source>A transverse crack that opens and closes with the shaft&apos;s bending (hinge model): the whole model is integrated by Newmark</source>
        <translation>En tverrgående sprekk som åpner og lukker seg med akslingens bøyning (hengselmodell): hele modellen integreres med Newmark</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="126"/>
        <source>Crack depth over shaft diameter, a/D (0 &lt; a/D &lt; 1)</source>
        <translation>Sprekkdybde over akseldiameter, a/D (0 &lt; a/D &lt; 1)</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="141"/>
        <source>Speed from:</source>
        <translation>Turtall fra:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="142"/>
        <source>Speed to:</source>
        <translation>Turtall til:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="143"/>
        <source>Speed steps:</source>
        <translation>Turtallssteg:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="144"/>
        <source>Operating speed:</source>
        <translation>Driftsturtall:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="145"/>
        <source>Modes:</source>
        <translation>Moder:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="146"/>
        <source>Reference:</source>
        <translation>Referanse:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="147"/>
        <source>Reference speed:</source>
        <translation>Referanseturtall:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="148"/>
        <source>Ramp from:</source>
        <translation>Rampe fra:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="149"/>
        <source>Ramp to:</source>
        <translation>Rampe til:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="150"/>
        <source>Ramp time:</source>
        <translation>Rampetid:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="151"/>
        <source>Kp:</source>
        <translation>Kp:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="152"/>
        <source>Ki:</source>
        <translation>Ki:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="153"/>
        <source>Duration:</source>
        <translation>Varighet:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="154"/>
        <source>Sample rate:</source>
        <translation>Samplingsrate:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="157"/>
        <source>Crack at:</source>
        <translation>Sprekk ved:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="158"/>
        <source>Crack depth a/D:</source>
        <translation>Sprekkdybde a/D:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="167"/>
        <source>Runs:</source>
        <translation>Kjøringer:</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="177"/>
        <source>Add a run from a run document: the JSON answer of rotortwin-cli modal, campbell, critical-speeds, unbalance or simulate, or a run exported here</source>
        <translation>Legg til en kjøring fra et kjøringsdokument: JSON-svaret fra rotortwin-cli modal, campbell, critical-speeds, unbalance eller simulate, eller en kjøring eksportert her</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="330"/>
        <source>Speed to must be above speed from.</source>
        <translation>Turtall til må være over turtall fra.</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="338"/>
        <source>Running %1 ...</source>
        <translation>Kjører %1 ...</translation>
    </message>
    <message>
        <source>Cancelling ...</source>
        <translation type="vanished">Avbryter ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="197"/>
        <source>Cancelled; nothing was added.</source>
        <translation>Avbrutt; ingenting ble lagt til.</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="361"/>
        <source>Failed: %1</source>
        <translation>Mislyktes: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="393"/>
        <source>Done in %1 ms.</source>
        <translation>Ferdig på %1 ms.</translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::UpdatingPage</name>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="54"/>
        <source>&amp;Run update</source>
        <translation>&amp;Kjør oppdatering</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="55"/>
        <source>Apply to model</source>
        <translation>Bruk på modellen</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="72"/>
        <source>Checked parameters are fitted (log-parametrised, so they stay positive)</source>
        <translation>Avkryssede parametere tilpasses (logaritmisk parametrisert, så de forblir positive)</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="74"/>
        <source>another parameter path, e.g. disks/*/mass_kg</source>
        <translation>en annen parametersti, f.eks. disks/*/mass_kg</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="75"/>
        <source>Add</source>
        <translation>Legg til</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="76"/>
        <source>Target</source>
        <translation>Mål</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="76"/>
        <source>Value</source>
        <translation>Verdi</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="76"/>
        <source>Weight</source>
        <translation>Vekt</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="80"/>
        <source>One undoable model edit (Ctrl+Z restores the model)</source>
        <translation>Én modellendring som kan angres (Ctrl+Z gjenoppretter modellen)</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="89"/>
        <source>Parameters:</source>
        <translation>Parametere:</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="98"/>
        <source>Targets (identified modes, measured 1x vectors):</source>
        <translation>Mål (identifiserte moder, målte 1x-vektorer):</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="108"/>
        <source>Parameters</source>
        <translation>Parametere</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="109"/>
        <source>Correlation</source>
        <translation>Korrelasjon</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="110"/>
        <source>Residuals</source>
        <translation>Residualer</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="199"/>
        <source>%1 — cannot be fitted: %2</source>
        <translation>%1 — kan ikke tilpasses: %2</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="208"/>
        <source>Not in this model, left out: %1</source>
        <translation>Finnes ikke i denne modellen, utelatt: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="250"/>
        <source>Natural frequency (%1)</source>
        <translation>Egenfrekvens (%1)</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="251"/>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="257"/>
        <source>Damping ratio of the %1 Hz mode (%2)</source>
        <translation>Dempingsforhold for %1 Hz-moden (%2)</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="267"/>
        <source>1x vector at %1 (selected log)</source>
        <translation>1x-vektor ved %1 (valgt logg)</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="268"/>
        <source>from the log</source>
        <translation>fra loggen</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="285"/>
        <source>No parameter is checked.</source>
        <translation>Ingen parameter er avkrysset.</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="298"/>
        <source>The weight of &apos;%1&apos; is not a positive number.</source>
        <translation>Vekten for «%1» er ikke et positivt tall.</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="327"/>
        <source>No target is checked.</source>
        <translation>Ingen mål er avkrysset.</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="335"/>
        <source>The model has no unbalance: 1x vector targets compare the model&apos;s unbalance response with the log (add one, or uncheck them).</source>
        <translation>Modellen har ingen ubalanse: 1x-vektormål sammenligner modellens ubalanserespons med loggen (legg til en, eller fjern avkryssingen for dem).</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="344"/>
        <source>model update</source>
        <translation>modelloppdatering</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="347"/>
        <source>Cancelling: the optimiser stops at its next model evaluation; the previous result stays ...</source>
        <translation>Avbryter: optimeringen stopper ved neste modellevaluering; forrige resultat beholdes ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="351"/>
        <source>Cancelled: %1 after %2 iteration(s); the previous result stays.</source>
        <translation>Avbrutt: %1 etter %2 iterasjon(er); forrige resultat beholdes.</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="427"/>
        <source>iteration %1 of at most %2</source>
        <translation>iterasjon %1 av høyst %2</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="428"/>
        <source>Running model update: iteration %1 (at most %2), cost %3 (start %4) ...</source>
        <translation>Kjører modelloppdatering: iterasjon %1 (høyst %2), kostnad %3 (start %4) ...</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="445"/>
        <source>%1 µm ∠%2° at %3 rpm</source>
        <translation>%1 µm ∠%2° ved %3 o/min</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="459"/>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="460"/>
        <source>Initial</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="461"/>
        <source>Updated</source>
        <translation>Oppdatert</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="462"/>
        <source>Change [%]</source>
        <translation>Endring [%]</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="463"/>
        <source>Std dev</source>
        <translation>Std.avvik</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="464"/>
        <source>Std dev [%]</source>
        <translation>Std.avvik [%]</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="465"/>
        <source>Identifiable</source>
        <translation>Identifiserbar</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="480"/>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="480"/>
        <source>NO</source>
        <translation>NEI</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="513"/>
        <source>Residual</source>
        <translation>Residual</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="513"/>
        <source>Before</source>
        <translation>Før</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="513"/>
        <source>After</source>
        <translation>Etter</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="526"/>
        <source>cost |r|²</source>
        <translation>kostnad |r|²</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="532"/>
        <source>%1 after %2 iterations; cost %3 → %4.</source>
        <translation>%1 etter %2 iterasjoner; kostnad %3 → %4.</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="533"/>
        <source>Converged</source>
        <translation>Konvergert</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="533"/>
        <source>Not converged</source>
        <translation>Ikke konvergert</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="538"/>
        <source>Warning: %1</source>
        <translation>Advarsel: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="549"/>
        <source>The model changed after the update ran; run the update again before applying it.</source>
        <translation>Modellen er endret etter at oppdateringen ble kjørt; kjør oppdateringen på nytt før du bruker den.</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="556"/>
        <source>Model updating: %1</source>
        <translation>Modelloppdatering: %1</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="564"/>
        <source>The updated model is not valid; nothing was changed:
%1</source>
        <translation>Den oppdaterte modellen er ugyldig; ingenting ble endret:
%1</translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="566"/>
        <source>Applied to the model (Edit &gt; Undo restores it).</source>
        <translation>Brukt på modellen (Rediger &gt; Angre gjenoppretter den).</translation>
    </message>
</context>
</TS>
