<?xml version='1.0' encoding='utf-8'?>
<TS version="2.1" language="en">
<context>
    <name>AnalysisJobs</name>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="396" />
        <source>The model has no drive (/drive: motor inertia and coupling): a time response with speed control needs one. Add it in the model file.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="401" />
        <source>Kp must be zero or positive (it is %1 N m s/rad).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="405" />
        <source>Ki must be zero or positive (it is %1 N m/rad).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="409" />
        <source>Duration must be above 0 s (it is %1 s).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="412" />
        <source>Sample rate must be above 0 Hz (it is %1 Hz).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="416" />
        <source>Duration times sample rate gives %1 samples; at most 2000000 are kept.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="423" />
        <source>Ramp time must be above 0 s (it is %1 s).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="427" />
        <source>Ramp from and Ramp to must be zero or positive speeds.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="431" />
        <source>Reference speed must be zero or positive.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="439" />
        <source>Unbalance response sweep</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="442" />
        <source>Time response with speed control</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="445" />
        <source>Modes at the operating speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="448" />
        <source>Campbell diagram</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="451" />
        <source>Critical speeds</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>AppSettings</name>
    <message>
        <location filename="../src/workbench/AppSettings.cpp" line="24" />
        <source>System default</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>ImportPanel</name>
    <message numerus="yes">
        <source>%n channel(s)</source>
        <translation><numerusform>%n channel</numerusform><numerusform>%n channels</numerusform></translation>
    </message>
    <message numerus="yes">
        <source>%n spectrum/spectra (frequency data)</source>
        <translation><numerusform>%n spectrum (frequency data)</numerusform><numerusform>%n spectra (frequency data)</numerusform></translation>
    </message>
</context>
<context>
    <name>ModalPanel</name>
    <message numerus="yes">
        <source>%n result(s); select one and accept it.</source>
        <translation><numerusform>%n result; select it and accept it.</numerusform><numerusform>%n results; select one and accept it.</numerusform></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="46" />
        <source>%1: unit "%2" is not a length; map it with a scale to mm or m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="59" />
        <source>Channel %1: the scale must be a finite, non-zero number</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="69" />
        <source>Channel %1: the model has no probe named "%2"</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="72" />
        <source>Channel %1: probe %2 is already mapped to another channel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="77" />
        <source>Only one channel can be the keyphasor (%1 are)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ReportWriter.cpp" line="258" />
        <source>%1: the PDF could not be written</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ReportWriter.cpp" line="272" />
        <location filename="../src/workbench/ReportWriter.cpp" line="279" />
        <source>%1: cannot write: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="139" />
        <source>%1: not in log '%2' (left out)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="146" />
        <source>%1: channel '%2' is in '%3', not a length (left out)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="154" />
        <source>%1: the measured vector is NaN (non-finite samples in '%2'; left out)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="206" />
        <source>every bearing</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="227" />
        <source>disk %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="230" />
        <source>bearing %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="231" />
        <source>node %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="271" />
        <source>unbalance</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="273" />
        <source>force</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="275" />
        <source>force and moment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="287" />
        <source>%1 g mm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1014" />
        <source>The model has no probes: add the rig's probes in the Model panel (the measured vectors are compared probe by probe).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1017" />
        <source>No log loaded: import a run with probe channels and a keyphasor (File &gt; Import log).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1021" />
        <source>Log '%1' is no longer loaded.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1023" />
        <source>Log '%1' has no keyphasor channel: map one in the Import panel (the 1x and 2x vectors need the shaft angle).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1030" />
        <source>Log '%1' has no channel mapped to a model probe: map the probe channels in the Import panel.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1592" />
        <source>The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 µm): the 2x fit describes noise, not a fault.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1754" />
        <source>Residual monitor: every probe and order within its threshold (the log agrees with the twin at %1 rpm).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1759" />
        <source>twin residual</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1781" />
        <source>spectrum</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1783" />
        <source>%1: ISO 10816-1 zone %2 (%3 mm/s RMS)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1817" />
        <source>orbit / full spectrum</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>SettingsDialog</name>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="9" />
        <source>Settings</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="16" />
        <source>&amp;Language:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="25" />
        <source>&amp;Displacement unit:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="34" />
        <source>&amp;Autosave every:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="40" />
        <source> s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="50" />
        <source>A new language applies to menus at once and to every panel after a restart.</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::workbench::ComparePanel</name>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="78" />
        <source>Probe</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="79" />
        <source>Measured 1x [%1 pk]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="80" />
        <source>Model 1x [%1 pk]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="81" />
        <source>Error [%]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="82" />
        <source>χ = X_true/X_model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="83" />
        <source>Measured lag [°]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="84" />
        <source>Model lag [°]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="85" />
        <source>Δ phase [°]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="93" />
        <source>Import a log with a keyphasor and probe channels to compare.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="111" />
        <source>Model: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="114" />
        <source>%1 at %2 rpm (%3 revolutions) against the model at the same speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="141" />
        <source>Residual: model - measured, 1x amplitude [%]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="142" />
        <source>error %</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::workbench::FaultsPanel</name>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="341" />
        <source>Cancel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="353" />
        <source>Load cases</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="354" />
        <source>Updating</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="355" />
        <source>Fault identification</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="356" />
        <source>Diagnosis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="358" />
        <source>The measured run the studies compare the model with (it needs probe channels and a keyphasor)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="366" />
        <source>Measured log:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="401" />
        <location filename="../src/workbench/FaultsPanel.cpp" line="1165" />
        <source>Case</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="401" />
        <source>Parameter paths (comma-separated, scaled together)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="401" />
        <source>Description</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="408" />
        <source>Checked cases are run; every path of a case is multiplied by the same increment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="413" />
        <source>Any model parameter path, e.g. bearings/0/kxx_n_per_m, disks/*/mass_kg, materials/0/youngs_modulus_pa</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="415" />
        <source>Add case</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="416" />
        <source>Remove case</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="417" />
        <source>Thesis LC1–LC5</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="419" />
        <source>Factors on the nominal value, separated by commas</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="421" />
        <source>Selected log (1x at its measured speed)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="422" />
        <source>Thesis digest, 20 Hz run (1200 rpm)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="423" />
        <source>None (amplitudes only, at the speed below)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="427" />
        <source> rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="430" />
        <source>&amp;Run study</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="431" />
        <source>Export CSV...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="434" />
        <source>largest change (any probe)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="448" />
        <source>Increments:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="449" />
        <source>Measured run:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="450" />
        <source>Speed:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="455" />
        <source>Tornado for:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="483" />
        <source>Case %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="499" />
        <source>Export load-case table</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="499" />
        <source>CSV table (*.csv)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="508" />
        <source>Table written to %1.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="523" />
        <source>Checked parameters are fitted (log-parametrised, so they stay positive)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="526" />
        <source>another parameter path, e.g. disks/*/mass_kg</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="527" />
        <source>Add</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="529" />
        <source>Target</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="529" />
        <source>Value</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="529" />
        <source>Weight</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="532" />
        <source>&amp;Run update</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="533" />
        <source>Apply to model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="535" />
        <source>One undoable model edit (Ctrl+Z restores the model)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="548" />
        <source>Parameters:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="557" />
        <source>Targets (identified modes, measured 1x vectors):</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="567" />
        <source>Parameters</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="568" />
        <source>Correlation</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="569" />
        <source>Residuals</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="611" />
        <source>1x as an unbalance</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="613" />
        <source>2x as</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="616" />
        <source>force (e.g. misalignment)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="617" />
        <source>force and moment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="618" />
        <source>Monte Carlo baseline (thesis), samples per node:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="624" />
        <source>&amp;Identify</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="661" />
        <source> % of the twin (at least 2 µm)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="662" />
        <source>&amp;Diagnose</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="669" />
        <source>Residual threshold:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="679" />
        <source>Findings (residual monitor and spectral rules):</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="697" />
        <source>A run produced by the twin itself, not a measurement</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="797" />
        <source>Natural frequency (%1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="798" />
        <source>%1 Hz</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="804" />
        <source>Damping ratio of the %1 Hz mode (%2)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="814" />
        <source>1x vector at %1 (selected log)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="815" />
        <source>from the log</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="899" />
        <source>Running %1 ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="962" />
        <source>Cancelling: the optimiser ends its current run, then the result is discarded ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="964" />
        <source>Cancelling ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="977" />
        <source>Cancelled: %1; nothing was changed.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="982" />
        <source>Failed: %1 (the message is shown on its page).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="988" />
        <source>Done: %1 in %2 ms (CPU %3 ms).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1047" />
        <source>The model has no probes: the study reports the 1x amplitude at each probe (add probes in the Model panel).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1052" />
        <source>The model has no unbalance: the study scales the model's unbalance response (add one in the Model panel).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1071" />
        <source>Case '%1' has no parameter path.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1075" />
        <source>No load case is checked.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1083" />
        <source>Increment '%1' is not a positive number.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1088" />
        <source>No increment given (e.g. 1.05, 1.10, ... 1.30).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1117" />
        <source>load-case study</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1165" />
        <source>Factor</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1169" />
        <source>%1 [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1171" />
        <source>%1 error [%]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1181" />
        <source>baseline</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1226" />
        <source>Change of 1x amplitude</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1227" />
        <source>Sensitivity at %1 rpm (probe with the largest change)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1229" />
        <source>Sensitivity at %1 rpm, probe %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1265" />
        <source>No load-case result to export: run the study first.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1272" />
        <location filename="../src/workbench/FaultsPanel.cpp" line="1279" />
        <source>Cannot write %1: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1298" />
        <source>No parameter is checked.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1313" />
        <source>The weight of '%1' is not a positive number.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1341" />
        <source>No target is checked.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1350" />
        <source>The model has no unbalance: 1x vector targets compare the model's unbalance response with the log (add one, or uncheck them).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1358" />
        <source>model update</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1406" />
        <source>%1 µm ∠%2° at %3 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1423" />
        <source>Parameter</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1424" />
        <source>Initial</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1425" />
        <source>Updated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1426" />
        <source>Change [%]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1427" />
        <source>Std dev</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1428" />
        <source>Std dev [%]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1429" />
        <source>Identifiable</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1444" />
        <location filename="../src/workbench/FaultsPanel.cpp" line="1896" />
        <source>yes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1444" />
        <source>NO</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1477" />
        <source>Residual</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1477" />
        <source>Before</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1477" />
        <source>After</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1490" />
        <source>cost |r|²</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1496" />
        <source>%1 after %2 iterations; cost %3 → %4.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1497" />
        <source>Converged</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1497" />
        <source>Not converged</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1502" />
        <source>Warning: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1515" />
        <source>The model changed after the update ran; run the update again before applying it.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1522" />
        <source>Model updating: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1531" />
        <source>The updated model is not valid; nothing was changed:
%1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1534" />
        <source>Applied to the model (Edit &gt; Undo restores it).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1555" />
        <source>Check 1x, 2x or both.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1564" />
        <source>fault identification</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1633" />
        <location filename="../src/workbench/FaultsPanel.cpp" line="1879" />
        <source>Order</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1634" />
        <source>Method</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1635" />
        <source>Load</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1636" />
        <source>Best z [mm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1637" />
        <source>At</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1638" />
        <source>Magnitude</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1639" />
        <source>Angle / phase [deg]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1640" />
        <source>Relative residual</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1641" />
        <source>Equations / evaluations</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1644" />
        <source>Residual map at %1 rpm (%2)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1658" />
        <source>Monte Carlo (thesis)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1658" />
        <source>least squares</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1674" />
        <source>%1x Monte Carlo (thesis)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1675" />
        <source>%1x least squares (%2)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1684" />
        <source> MC</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1714" />
        <source>diagnosis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1851" />
        <source>Finding</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1851" />
        <source>Confidence</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1851" />
        <source>Channel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1851" />
        <source>Source</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1851" />
        <source>Evidence</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1869" />
        <source>No finding at %1 rpm: the log agrees with the twin within the thresholds and no spectral rule fired.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1878" />
        <source>Probe</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1880" />
        <source>Measured [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1881" />
        <source>Twin [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1882" />
        <source>Residual [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1883" />
        <source>Threshold [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1884" />
        <source>Exceeded</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1896" />
        <source>no</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::workbench::ImportPanel</name>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="34" />
        <source>&amp;Import</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="38" />
        <source>Browse...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="39" />
        <source>Choose or drop a log file (.csv .mat .lvm .uff .wav)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="42" />
        <source> Hz</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="43" />
        <source>from file</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="44" />
        <source>Sample rate for files that do not state one</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="50" />
        <source>File:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="51" />
        <source>Sample rate:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="53" />
        <source>Channel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="54" />
        <source>File unit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="55" />
        <source>Rate [Hz]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="56" />
        <source>Samples</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="57" />
        <source>Role</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="58" />
        <source>Probe</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="59" />
        <source>Unit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="60" />
        <source>Scale</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="96" />
        <source>Choose a log</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="98" />
        <source>Rig logs (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ImportPanel.cpp" line="123" />
        <source>%n channel(s)</source>
        <translation><numerusform>%n channel</numerusform><numerusform>%n channels</numerusform></translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ImportPanel.cpp" line="125" />
        <source>%n spectrum/spectra (frequency data)</source>
        <translation><numerusform>%n spectrum (frequency data)</numerusform><numerusform>%n spectra (frequency data)</numerusform></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="153" />
        <source>unused</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="154" />
        <source>probe</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="155" />
        <source>keyphasor</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="218" />
        <source>Choose a file first.</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::workbench::MainWindow</name>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="193" />
        <source>&lt;model as opened&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="389" />
        <source>About RotorTwin</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="390" />
        <source>&lt;b&gt;RotorTwin&lt;/b&gt; %1&lt;br&gt;Digital-twin workbench for rotor test rigs (Bently Nevada RK 4).&lt;br&gt;GPL-3.0-or-later.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="416" />
        <source>&amp;File</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="417" />
        <source>&amp;Edit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="418" />
        <source>&amp;View</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="419" />
        <source>&amp;Analysis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="420" />
        <source>&amp;Help</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="421" />
        <source>Open &amp;recent</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="422" />
        <source>Time traces</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="422" />
        <location filename="../src/workbench/MainWindow.cpp" line="1246" />
        <source>Orbits</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="422" />
        <location filename="../src/workbench/MainWindow.cpp" line="1247" />
        <source>Spectrum</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="423" />
        <location filename="../src/workbench/MainWindow.cpp" line="1245" />
        <source>Bode</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="423" />
        <source>Polar</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="423" />
        <location filename="../src/workbench/MainWindow.cpp" line="1248" />
        <source>Campbell</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="424" />
        <source>Waterfall</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="424" />
        <source>Mode shapes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="424" />
        <source>3D shaft</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="427" />
        <source>Import</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="427" />
        <source>Modal identification</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="428" />
        <source>Model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="428" />
        <source>Simulation</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="429" />
        <source>Compare</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="429" />
        <source>History</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="433" />
        <source>&amp;Open model...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="434" />
        <source>&amp;Open project or model...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="435" />
        <source>&amp;Import log...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="436" />
        <source>&amp;Save project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="437" />
        <source>Save project &amp;as...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="438" />
        <source>Export &amp;report (HTML/PDF)...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="439" />
        <source>&amp;Export current view (PNG/SVG/CSV)...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="440" />
        <source>&amp;Quit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="441" />
        <source>&amp;Settings...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="442" />
        <source>&amp;Run analysis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="443" />
        <source>&amp;Cancel analysis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="444" />
        <source>&amp;About RotorTwin</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="451" />
        <source>Show %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="455" />
        <source>Units: displacement %1 pk, speed rpm, frequency Hz, stiffness N/m, damping N s/m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="473" />
        <source>untitled</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="478" />
        <source>Model: %1, L = %2 m, %3 disks, %4 bearings, %5 probes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="529" />
        <source>Cannot open model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="555" />
        <source>Logs not found: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="569" />
        <source>Cannot open project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="599" />
        <source>Cannot save project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="606" />
        <source>Saved %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="626" />
        <source>Cannot import log</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="642" />
        <source>Recover unsaved work?</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="643" />
        <source>RotorTwin did not close normally. Recover the project as it was at the last autosave (%1)?</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="662" />
        <source>Recovered the autosaved project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="666" />
        <source>Recovery failed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="711" />
        <source>Model: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="713" />
        <source>Model response %1 ms</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="726" />
        <source>Signal</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="733" />
        <source> (simulated)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="782" />
        <source>%1 measured%2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="821" />
        <source>%1/%2 measured%3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="872" />
        <source>shaft speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="873" />
        <source>reference speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="926" />
        <source>%1 model (live)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="968" />
        <source>%1 measured</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="992" />
        <source>%1/%2 model 1x (live)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1029" />
        <source>Operating deflection at %1 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1035" />
        <source>1x unbalance response</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1051" />
        <source>normalised</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1053" />
        <source>Modes at %1 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1064" />
        <source>mode %1: %2 Hz %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1095" />
        <source>1x operating deflection at %1 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1152" />
        <source>mode %1 %2 (live)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1183" />
        <source>Unsaved changes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1184" />
        <source>The project has unsaved changes. Save them?</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1205" />
        <source>Open a rotor model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1207" />
        <source>Rotor models (*.rotor.json)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1218" />
        <source>Open</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1220" />
        <source>Projects and models (*.rotortwin.json *.rotor.json);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1228" />
        <source>Save project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1228" />
        <source>RotorTwin projects (*.rotortwin.json)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1255" />
        <source>Export report</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1255" />
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1260" />
        <source>Report</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1262" />
        <source>Report written to %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1272" />
        <source>Export 3D view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1272" />
        <source>PNG image (*.png)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1274" />
        <location filename="../src/workbench/MainWindow.cpp" line="1295" />
        <source>Export</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1282" />
        <source>Export view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1284" />
        <source>PNG image (*.png);;SVG image (*.svg);;CSV data (*.csv)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::workbench::ModalPanel</name>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="48" />
        <source>&amp;Identify</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="49" />
        <source>&amp;Accept into model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="61" />
        <source> Hz</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="69" />
        <source> kg</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="70" />
        <source>Mass for k = (2π fn)² m and c = 2 m ζ (2π fn); an equivalent value</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="74" />
        <source>Method</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="74" />
        <source>fn [Hz]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="74" />
        <source>ζ</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="74" />
        <source>k [N/m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="74" />
        <source>c [N s/m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="85" />
        <source>Hammer test log:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="86" />
        <source>Channel:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="91" />
        <source>Band:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="92" />
        <source>Mass:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="96" />
        <source>Into bearing:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="119" />
        <source>(project only)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="163" />
        <source>Import a hammer-test log first.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="197" />
        <source>Decay</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="232" />
        <source>peak + half power</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="246" />
        <source>log decrement</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="250" />
        <location filename="../src/workbench/ModalPanel.cpp" line="282" />
        <source>Stabilisation diagram (LSCF)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="257" />
        <source>stable</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="261" />
        <source>not stable</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="271" />
        <source>Frequency [Hz]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="274" />
        <source>Model order</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="284" />
        <source>LSCF stable pole</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="287" />
        <source>Stabilisation diagram: needs complex data (a decay or an FRF); this spectrum is magnitude only</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="296" />
        <source>Identification failed: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="301" />
        <source>No peak found in the band.</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ModalPanel.cpp" line="302" />
        <source>%n result(s); select one and accept it.</source>
        <translation><numerusform>%n result; select it and accept it.</numerusform><numerusform>%n results; select one and accept it.</numerusform></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="344" />
        <source>Select a result to accept.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="384" />
        <source>Identified %1 = %2 N/m into %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="390" />
        <source>Rejected: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="394" />
        <source>Accepted fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::workbench::ModelEditorPanel</name>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68" />
        <source>Shaft</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68" />
        <source>Disks</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68" />
        <source>Bearings</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68" />
        <source>Probes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68" />
        <source>Unbalances</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="82" />
        <source>Add</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="83" />
        <source>Remove</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="208" />
        <source>Length [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="209" />
        <source>Outer Ø start [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="210" />
        <source>Outer Ø end [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="211" />
        <source>Inner Ø start [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="212" />
        <source>Inner Ø end [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="213" />
        <source>Material</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="230" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="245" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="261" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="266" />
        <source>Name</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="231" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="246" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="262" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="267" />
        <source>Position [m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="232" />
        <source>Mass [kg]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="233" />
        <source>Ip [kg m²]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="234" />
        <source>Id [kg m²]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="263" />
        <source>Angle [°]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="268" />
        <source>m e [kg m]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="269" />
        <source>Phase [°]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="342" />
        <source>%1: "%2" is not a number</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="347" />
        <source>Set %1 of %2 %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="356" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="407" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="438" />
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="520" />
        <source>Rejected: </source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="404" />
        <source>Add to %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="435" />
        <source>Remove from %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="481" />
        <source>No bearing to tune</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="487" />
        <source>Live tuning: bearing "%1"%2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="489" />
        <source> (tabulated: the whole table scales)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="515" />
        <source>Tune %1 of %2</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::workbench::RotorSchematicWidget</name>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="35" />
        <source>Click a section, disk, bearing, probe or unbalance to edit it</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="125" />
        <source>No shaft sections</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="221" />
        <source>%1 nodes, L = %2 m</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::workbench::SimulationPanel</name>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="41" />
        <source>&amp;Run</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="42" />
        <source>Cancel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="57" />
        <location filename="../src/workbench/SimulationPanel.cpp" line="80" />
        <location filename="../src/workbench/SimulationPanel.cpp" line="81" />
        <location filename="../src/workbench/SimulationPanel.cpp" line="82" />
        <source> rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="69" />
        <source>Constant speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="70" />
        <source>Ramp</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="83" />
        <location filename="../src/workbench/SimulationPanel.cpp" line="87" />
        <source> s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="85" />
        <source> N m s/rad</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="86" />
        <source> N m/rad</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="88" />
        <source> Hz</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="99" />
        <source>Proportional gain of the motor speed controller; Kp = Ki = 0 designs both from the drive inertia for a 2 Hz closed loop</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="107" />
        <source>Double-click to rename; checked runs are drawn in the views</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="108" />
        <source>Remove run</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="112" />
        <source>Analysis:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="113" />
        <source>Speed from:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="114" />
        <source>Speed to:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="115" />
        <source>Speed steps:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="116" />
        <source>Operating speed:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="117" />
        <source>Modes:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="118" />
        <source>Reference:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="119" />
        <source>Reference speed:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="120" />
        <source>Ramp from:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="121" />
        <source>Ramp to:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="122" />
        <source>Ramp time:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="123" />
        <source>Kp:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="124" />
        <source>Ki:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="125" />
        <source>Duration:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="126" />
        <source>Sample rate:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="135" />
        <source>Runs:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="236" />
        <source>Speed to must be above speed from.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="244" />
        <source>Running %1 ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="284" />
        <source>Cancelling ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="295" />
        <source>Cancelled; nothing was added.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="301" />
        <source>Failed: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="316" />
        <source>Done in %1 ms.</source>
        <translation type="unfinished" />
    </message>
</context>
</TS>