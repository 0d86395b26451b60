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
        <translation type="vanished">
            <numerusform>%n channel</numerusform>
            <numerusform>%n channels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n spectrum/spectra (frequency data)</source>
        <translation type="vanished">
            <numerusform>%n spectrum (frequency data)</numerusform>
            <numerusform>%n spectra (frequency data)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ModalPanel</name>
    <message numerus="yes">
        <source>%n result(s); select one and accept it.</source>
        <translation type="vanished">
            <numerusform>%n result; select it and accept it.</numerusform>
            <numerusform>%n results; select one and accept it.</numerusform>
        </translation>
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
        <location filename="../src/workbench/FaultsPanel.cpp" line="1057" />
        <source>The model has no probes: add the rig's probes in the Model panel (the measured vectors are compared probe by probe).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1060" />
        <source>No log loaded: import a run with probe channels and a keyphasor (File &gt; Import log).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1064" />
        <source>Log '%1' is no longer loaded.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1066" />
        <source>Log '%1' has no keyphasor channel: map one in the Import panel (the 1x and 2x vectors need the shaft angle).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1073" />
        <source>Log '%1' has no channel mapped to a model probe: map the probe channels in the Import panel.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1658" />
        <source>The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 µm): the 2x fit describes noise, not a fault.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1820" />
        <source>Residual monitor: every probe and order within its threshold (the log agrees with the twin at %1 rpm).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1825" />
        <source>twin residual</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1847" />
        <source>spectrum</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1849" />
        <source>%1: ISO 10816-1 zone %2 (%3 mm/s RMS)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1883" />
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
    <name>rotortwin::views::BodeView</name>
    <message>
        <location filename="../src/views/BodeView.cpp" line="23" />
        <source>Speed [rpm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/BodeView.cpp" line="37" />
        <source>Amplitude [%1 0-pk]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/BodeView.cpp" line="38" />
        <source>Phase lag [deg]</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::CampbellView</name>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="23" />
        <source>Spin speed [rpm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="24" />
        <source>Natural frequency [Hz]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="86" />
        <source>Forward whirl</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="87" />
        <source>Backward whirl</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="88" />
        <source>Whirl not determined</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="112" />
        <location filename="../src/views/CampbellView.cpp" line="122" />
        <source>%1x</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="130" />
        <source>Critical speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="140" />
        <source>%1 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="141" />
        <source>%1: %2 rpm</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::ChartViewBase</name>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="293" />
        <location filename="../src/views/ChartViewBase.cpp" line="297" />
        <location filename="../src/views/ChartViewBase.cpp" line="305" />
        <location filename="../src/views/ChartViewBase.cpp" line="320" />
        <location filename="../src/views/ChartViewBase.cpp" line="328" />
        <location filename="../src/views/ChartViewBase.cpp" line="331" />
        <source>Cannot write %1: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="295" />
        <source>Cannot encode the PNG image %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="550" />
        <source>Reset zoom</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="555" />
        <source>Export chart</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="562" />
        <source>Export failed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="565" />
        <source>Export PNG...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="567" />
        <source>PNG image (*.png)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="569" />
        <source>Export SVG...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="571" />
        <source>SVG image (*.svg)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="573" />
        <source>Export data as CSV...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="575" />
        <source>CSV table (*.csv)</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::ModeShapeView</name>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="23" />
        <source>Axial position z [mm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="62" />
        <source>Deflection [%1]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="72" />
        <source> (x plane)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="73" />
        <source> (y plane)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="111" />
        <source>FE nodes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="122" />
        <source>Bearings, disks, probes</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::OrbitView</name>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="26" />
        <source>x [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="27" />
        <source>y [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="34" />
        <source>Station:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="87" />
        <source>all stations</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="94" />
        <source>x (horizontal) [%1]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="95" />
        <source>y (vertical) [%1]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="107" />
        <source> (filtered)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="107" />
        <source> (direct)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="127" />
        <source> keyphasor</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="140" />
        <source>Keyphasor</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::PolarView</name>
    <message>
        <location filename="../src/views/PolarView.cpp" line="23" />
        <source>Phase lag [deg]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/PolarView.cpp" line="39" />
        <source>Amplitude [%1 0-pk]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/PolarView.cpp" line="67" />
        <source> speed</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::ResidualMapView</name>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="25" />
        <source>Axial position z [mm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="29" />
        <source>Relative residual [-]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="124" />
        <source>Best position</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::ShaftView</name>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="74" />
        <location filename="../src/views/ShaftView.cpp" line="334" />
        <source>Play</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="82" />
        <source>Playback speed: cycles per second (harmonic) or recorded seconds per second (time)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="89" />
        <source>Amplitude scale: drawn displacement / true displacement</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="98" />
        <source>Orbit trails</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="102" />
        <source>Reset view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="109" />
        <source>Speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="111" />
        <source>Scale</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="241" />
        <source>The 3D view has no image to export (no OpenGL context?)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="242" />
        <source>Cannot write %1: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="286" />
        <source>   phase %1°</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="317" />
        <source>   t = %1 s</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="320" />
        <source>   scale x%1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="334" />
        <source>Pause</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::SpectrumView</name>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="31" />
        <location filename="../src/views/SpectrumView.cpp" line="122" />
        <source>Frequency [Hz]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="105" />
        <source>Amplitude [%1 0-pk]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="121" />
        <source>Frequency [Hz] (negative: backward whirl, positive: forward)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="182" />
        <location filename="../src/views/SpectrumView.cpp" line="191" />
        <source>%1x</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="246" />
        <source>Log amplitude</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::TimeTraceView</name>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="25" />
        <source>Time [s]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="26" />
        <source>Signal</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="34" />
        <source>Cursor A</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="34" />
        <source>Cursor B</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="86" />
        <source>Speed [rpm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="126" />
        <source> [see legend]</source>
        <translation type="unfinished" />
    </message>
</context>
<context>
    <name>rotortwin::views::WaterfallView</name>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="57" />
        <source>Frequency [Hz]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="72" />
        <source>Source:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="108" />
        <source>(unnamed)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="219" />
        <source>Colour: amplitude, 0 dB = %1 %2 0-pk, range %3 dB</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="223" />
        <source>Offset spectra, largest peak = %1 %2 0-pk</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="265" />
        <source>Colour map</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="266" />
        <source>Offset lines</source>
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
        <location filename="../src/workbench/FaultsPanel.cpp" line="346" />
        <source>Cancel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="358" />
        <source>Load cases</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="359" />
        <source>Updating</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="360" />
        <source>Fault identification</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="361" />
        <source>Diagnosis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="363" />
        <source>The measured run the studies compare the model with (it needs probe channels and a keyphasor)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="371" />
        <source>Measured log:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="405" />
        <location filename="../src/workbench/FaultsPanel.cpp" line="1208" />
        <source>Case</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="405" />
        <source>Parameter paths (comma-separated, scaled together)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="405" />
        <source>Description</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="412" />
        <source>Checked cases are run; every path of a case is multiplied by the same increment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="417" />
        <source>Any model parameter path, e.g. bearings/0/kxx_n_per_m, disks/*/mass_kg, materials/0/youngs_modulus_pa</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="419" />
        <source>Add case</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="420" />
        <source>Remove case</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="421" />
        <source>Thesis LC1–LC5</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="423" />
        <source>Factors on the nominal value, separated by commas</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="425" />
        <source>Selected log (1x at its measured speed)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="426" />
        <source>Thesis digest, 20 Hz run (1200 rpm)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="427" />
        <source>None (amplitudes only, at the speed below)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="431" />
        <source> rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="434" />
        <source>&amp;Run study</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="435" />
        <source>Export CSV...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="438" />
        <source>largest change (any probe)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="452" />
        <source>Increments:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="453" />
        <source>Measured run:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="454" />
        <source>Speed:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="459" />
        <source>Tornado for:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="487" />
        <source>Case %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="503" />
        <source>Export load-case table</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="503" />
        <source>CSV table (*.csv)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="512" />
        <source>Table written to %1.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="527" />
        <source>Checked parameters are fitted (log-parametrised, so they stay positive)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="530" />
        <source>another parameter path, e.g. disks/*/mass_kg</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="531" />
        <source>Add</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="533" />
        <source>Target</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="533" />
        <source>Value</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="533" />
        <source>Weight</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="536" />
        <source>&amp;Run update</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="537" />
        <source>Apply to model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="539" />
        <source>One undoable model edit (Ctrl+Z restores the model)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="552" />
        <source>Parameters:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="561" />
        <source>Targets (identified modes, measured 1x vectors):</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="571" />
        <source>Parameters</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="572" />
        <source>Correlation</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="573" />
        <source>Residuals</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="615" />
        <source>1x as an unbalance</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="617" />
        <source>2x as</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="620" />
        <source>force (e.g. misalignment)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="621" />
        <source>force and moment</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="622" />
        <source>Monte Carlo baseline (thesis), samples per node:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="628" />
        <source>&amp;Identify</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="665" />
        <source> % of the twin (at least 2 µm)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="666" />
        <source>&amp;Diagnose</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="673" />
        <source>Residual threshold:</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="683" />
        <source>Findings (residual monitor and spectral rules):</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="701" />
        <source>A run produced by the twin itself, not a measurement</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="810" />
        <source>Natural frequency (%1)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="811" />
        <source>%1 Hz</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="817" />
        <source>Damping ratio of the %1 Hz mode (%2)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="827" />
        <source>1x vector at %1 (selected log)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="828" />
        <source>from the log</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="914" />
        <source>Running %1 ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="977" />
        <source>Cancelling: the optimiser stops at its next model evaluation; the previous result stays ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="979" />
        <source>Cancelling ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="994" />
        <source>iteration %1 of at most %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="996" />
        <source>Running model update: iteration %1 (at most %2), cost %3 (start %4) ...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1016" />
        <source>Cancelled: %1 after %2 iteration(s); the previous result stays.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1020" />
        <source>Cancelled: %1; nothing was changed.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1025" />
        <source>Failed: %1 (the message is shown on its page).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1031" />
        <source>Done: %1 in %2 ms (CPU %3 ms).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1090" />
        <source>The model has no probes: the study reports the 1x amplitude at each probe (add probes in the Model panel).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1095" />
        <source>The model has no unbalance: the study scales the model's unbalance response (add one in the Model panel).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1114" />
        <source>Case '%1' has no parameter path.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1118" />
        <source>No load case is checked.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1126" />
        <source>Increment '%1' is not a positive number.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1131" />
        <source>No increment given (e.g. 1.05, 1.10, ... 1.30).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1160" />
        <source>load-case study</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1208" />
        <source>Factor</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1212" />
        <source>%1 [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1214" />
        <source>%1 error [%]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1224" />
        <source>baseline</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1269" />
        <source>Change of 1x amplitude</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1270" />
        <source>Sensitivity at %1 rpm (probe with the largest change)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1272" />
        <source>Sensitivity at %1 rpm, probe %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1308" />
        <source>No load-case result to export: run the study first.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1315" />
        <location filename="../src/workbench/FaultsPanel.cpp" line="1322" />
        <source>Cannot write %1: %2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1341" />
        <source>No parameter is checked.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1356" />
        <source>The weight of '%1' is not a positive number.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1384" />
        <source>No target is checked.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1393" />
        <source>The model has no unbalance: 1x vector targets compare the model's unbalance response with the log (add one, or uncheck them).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1402" />
        <source>model update</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1472" />
        <source>%1 µm ∠%2° at %3 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1489" />
        <source>Parameter</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1490" />
        <source>Initial</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1491" />
        <source>Updated</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1492" />
        <source>Change [%]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1493" />
        <source>Std dev</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1494" />
        <source>Std dev [%]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1495" />
        <source>Identifiable</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1510" />
        <location filename="../src/workbench/FaultsPanel.cpp" line="1962" />
        <source>yes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1510" />
        <source>NO</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1543" />
        <source>Residual</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1543" />
        <source>Before</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1543" />
        <source>After</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1556" />
        <source>cost |r|²</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1562" />
        <source>%1 after %2 iterations; cost %3 → %4.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1563" />
        <source>Converged</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1563" />
        <source>Not converged</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1568" />
        <source>Warning: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1581" />
        <source>The model changed after the update ran; run the update again before applying it.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1588" />
        <source>Model updating: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1597" />
        <source>The updated model is not valid; nothing was changed:
%1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1600" />
        <source>Applied to the model (Edit &gt; Undo restores it).</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1621" />
        <source>Check 1x, 2x or both.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1630" />
        <source>fault identification</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1699" />
        <location filename="../src/workbench/FaultsPanel.cpp" line="1945" />
        <source>Order</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1700" />
        <source>Method</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1701" />
        <source>Load</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1702" />
        <source>Best z [mm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1703" />
        <source>At</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1704" />
        <source>Magnitude</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1705" />
        <source>Angle / phase [deg]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1706" />
        <source>Relative residual</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1707" />
        <source>Equations / evaluations</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1710" />
        <source>Residual map at %1 rpm (%2)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1724" />
        <source>Monte Carlo (thesis)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1724" />
        <source>least squares</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1740" />
        <source>%1x Monte Carlo (thesis)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1741" />
        <source>%1x least squares (%2)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1750" />
        <source> MC</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1780" />
        <source>diagnosis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1917" />
        <source>Finding</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1917" />
        <source>Confidence</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1917" />
        <source>Channel</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1917" />
        <source>Source</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1917" />
        <source>Evidence</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1935" />
        <source>No finding at %1 rpm: the log agrees with the twin within the thresholds and no spectral rule fired.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1944" />
        <source>Probe</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1946" />
        <source>Measured [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1947" />
        <source>Twin [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1948" />
        <source>Residual [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1949" />
        <source>Threshold [µm]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1950" />
        <source>Exceeded</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1962" />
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
        <location filename="../src/workbench/MainWindow.cpp" line="196" />
        <source>&lt;model as opened&gt;</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="421" />
        <source>About RotorTwin</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="422" />
        <source>&lt;b&gt;RotorTwin&lt;/b&gt; %1&lt;br&gt;Digital-twin workbench for rotor test rigs (Bently Nevada RK 4).&lt;br&gt;GPL-3.0-or-later.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="448" />
        <source>&amp;File</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="449" />
        <source>&amp;Edit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="450" />
        <source>&amp;View</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="451" />
        <source>&amp;Analysis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="452" />
        <source>&amp;Help</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="453" />
        <source>Open &amp;recent</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="454" />
        <source>Time traces</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="454" />
        <location filename="../src/workbench/MainWindow.cpp" line="1282" />
        <source>Orbits</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="454" />
        <location filename="../src/workbench/MainWindow.cpp" line="1283" />
        <source>Spectrum</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="455" />
        <location filename="../src/workbench/MainWindow.cpp" line="1281" />
        <source>Bode</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="455" />
        <source>Polar</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="455" />
        <location filename="../src/workbench/MainWindow.cpp" line="1284" />
        <source>Campbell</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="456" />
        <source>Waterfall</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="456" />
        <source>Mode shapes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="456" />
        <source>3D shaft</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="459" />
        <source>Import</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="459" />
        <source>Modal identification</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="460" />
        <source>Model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="460" />
        <source>Simulation</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="461" />
        <source>Compare</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="461" />
        <source>History</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="462" />
        <source>Faults</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="466" />
        <source>&amp;Open model...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="467" />
        <source>&amp;Open project or model...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="468" />
        <source>&amp;Import log...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="469" />
        <source>&amp;Save project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="470" />
        <source>Save project &amp;as...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="471" />
        <source>Export &amp;report (HTML/PDF)...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="472" />
        <source>&amp;Export current view (PNG/SVG/CSV)...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="473" />
        <source>&amp;Quit</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="474" />
        <source>&amp;Settings...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="475" />
        <source>&amp;Run analysis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="476" />
        <source>&amp;Cancel analysis</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="477" />
        <source>&amp;Fault studies...</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="478" />
        <source>&amp;About RotorTwin</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="485" />
        <source>Show %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="489" />
        <source>Units: displacement %1 pk, speed rpm, frequency Hz, stiffness N/m, damping N s/m</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="507" />
        <source>untitled</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="512" />
        <source>Model: %1, L = %2 m, %3 disks, %4 bearings, %5 probes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="563" />
        <source>Cannot open model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="589" />
        <source>Logs not found: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="603" />
        <source>Cannot open project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="633" />
        <source>Cannot save project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="640" />
        <source>Saved %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="660" />
        <source>Cannot import log</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="676" />
        <source>Recover unsaved work?</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="677" />
        <source>RotorTwin did not close normally. Recover the project as it was at the last autosave (%1)?</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="696" />
        <source>Recovered the autosaved project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="700" />
        <source>Recovery failed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="747" />
        <source>Model: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="749" />
        <source>Model response %1 ms</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="762" />
        <source>Signal</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="769" />
        <source> (simulated)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="818" />
        <source>%1 measured%2</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="857" />
        <source>%1/%2 measured%3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="908" />
        <source>shaft speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="909" />
        <source>reference speed</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="962" />
        <source>%1 model (live)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1004" />
        <source>%1 measured</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1028" />
        <source>%1/%2 model 1x (live)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1065" />
        <source>Operating deflection at %1 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1071" />
        <source>1x unbalance response</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1087" />
        <source>normalised</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1089" />
        <source>Modes at %1 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1100" />
        <source>mode %1: %2 Hz %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1131" />
        <source>1x operating deflection at %1 rpm</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1188" />
        <source>mode %1 %2 (live)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1219" />
        <source>Unsaved changes</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1220" />
        <source>The project has unsaved changes. Save them?</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1241" />
        <source>Open a rotor model</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1243" />
        <source>Rotor models (*.rotor.json)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1254" />
        <source>Open</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1256" />
        <source>Projects and models (*.rotortwin.json *.rotor.json);;All files (*)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1264" />
        <source>Save project</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1264" />
        <source>RotorTwin projects (*.rotortwin.json)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1291" />
        <source>Export report</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1291" />
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1296" />
        <source>Report</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1298" />
        <source>Report written to %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1308" />
        <source>Export 3D view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1308" />
        <source>PNG image (*.png)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1310" />
        <location filename="../src/workbench/MainWindow.cpp" line="1331" />
        <source>Export</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1318" />
        <source>Export view</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1320" />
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
        <location filename="../src/workbench/ModalPanel.cpp" line="124" />
        <source>(project only)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="168" />
        <source>Import a hammer-test log first.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="202" />
        <source>Decay</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="237" />
        <source>peak + half power</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="251" />
        <source>log decrement</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="255" />
        <location filename="../src/workbench/ModalPanel.cpp" line="287" />
        <source>Stabilisation diagram (LSCF)</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="262" />
        <source>stable</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="266" />
        <source>not stable</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="276" />
        <source>Frequency [Hz]</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="279" />
        <source>Model order</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="289" />
        <source>LSCF stable pole</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="292" />
        <source>Stabilisation diagram: needs complex data (a decay or an FRF); this spectrum is magnitude only</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="301" />
        <source>Identification failed: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="306" />
        <source>No peak found in the band.</source>
        <translation type="unfinished" />
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ModalPanel.cpp" line="307" />
        <source>%n result(s); select one and accept it.</source>
        <translation><numerusform>%n result; select it and accept it.</numerusform><numerusform>%n results; select one and accept it.</numerusform></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="349" />
        <source>Select a result to accept.</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="389" />
        <source>Identified %1 = %2 N/m into %3</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="395" />
        <source>Rejected: %1</source>
        <translation type="unfinished" />
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="399" />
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