<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>AnalysisJobs</name>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="398"/>
        <source>The model has no drive (/drive: motor inertia and coupling): a time response with speed control needs one. Add it in the model file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="403"/>
        <source>Kp must be zero or positive (it is %1 N m s/rad).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="407"/>
        <source>Ki must be zero or positive (it is %1 N m/rad).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="411"/>
        <source>Duration must be above 0 s (it is %1 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="414"/>
        <source>Sample rate must be above 0 Hz (it is %1 Hz).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="418"/>
        <source>Duration times sample rate gives %1 samples; at most 2000000 are kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="425"/>
        <source>Ramp time must be above 0 s (it is %1 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="429"/>
        <source>Ramp from and Ramp to must be zero or positive speeds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="433"/>
        <source>Reference speed must be zero or positive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="441"/>
        <source>Unbalance response sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="444"/>
        <source>Time response with speed control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="447"/>
        <source>Modes at the operating speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="450"/>
        <source>Campbell diagram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="453"/>
        <source>Critical speeds</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>AppSettings</name>
    <message>
        <location filename="../src/workbench/AppSettings.cpp" line="25"/>
        <source>System default</source>
        <translation type="unfinished"></translation>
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
        <location filename="../src/workbench/ComparePanel.cpp" line="46"/>
        <source>%1: unit &quot;%2&quot; is not a length; map it with a scale to mm or m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="103"/>
        <source>%1 is a table of measured 1X vectors (speed, amplitude and phase per row; RotorTwin reads it with its layout "%2"), not a log of samples over time, so there is nothing to import as a log and no sample rate to enter. To see the model against it, name it in the "measurements" list of the model file and open that model, as models/rk4-two-disk-fitted.rotor.json does with its copy of the RK 4 campaign's tables. To balance with it, choose it as a vector table in Analysis &gt; Balancing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="68"/>
        <source>. Enter the sample rate in the Sample rate field above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="69"/>
        <source>. Import the file through the Import panel and enter its sample rate there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="73"/>
        <source>. Nothing was imported; copy the file again from where it was recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="91"/>
        <source>Channel %1: the scale must be a finite, non-zero number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="101"/>
        <source>Channel %1: the model has no probe named &quot;%2&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="104"/>
        <source>Channel %1: probe %2 is already mapped to another channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="109"/>
        <source>Only one channel can be the keyphasor (%1 are)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ReportWriter.cpp" line="285"/>
        <source>%1: the PDF could not be written</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ReportWriter.cpp" line="269"/>
        <location filename="../src/workbench/ReportWriter.cpp" line="299"/>
        <location filename="../src/workbench/ReportWriter.cpp" line="307"/>
        <location filename="../src/workbench/ReportWriter.cpp" line="314"/>
        <source>%1: cannot write: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="140"/>
        <source>%1: not in log &apos;%2&apos; (left out)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="147"/>
        <source>%1: channel &apos;%2&apos; is in &apos;%3&apos;, not a length (left out)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="155"/>
        <source>%1: the measured vector is NaN (non-finite samples in &apos;%2&apos;; left out)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="212"/>
        <source>every bearing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="233"/>
        <source>disk %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="236"/>
        <source>bearing %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="237"/>
        <source>node %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="277"/>
        <source>unbalance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="279"/>
        <source>force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="281"/>
        <source>force and moment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="293"/>
        <source>%1 g mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1169"/>
        <source>The model has no probes: add the rig&apos;s probes in the Model panel (the measured vectors are compared probe by probe).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1172"/>
        <source>No log loaded: import a run with probe channels and a keyphasor (File &gt; Import log).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1176"/>
        <source>Log &apos;%1&apos; is no longer loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1178"/>
        <source>Log &apos;%1&apos; has no keyphasor channel: map one in the Import panel (the 1x and 2x vectors need the shaft angle).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1185"/>
        <source>Log &apos;%1&apos; has no channel mapped to a model probe: map the probe channels in the Import panel.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1770"/>
        <source>The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 µm): the 2x fit describes noise, not a fault.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1904"/>
        <source>bearing envelope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1912"/>
        <source>%1: envelope band %2-%3 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="2039"/>
        <source>No residual monitor: it compares the 1x and 2x vectors with the twin&apos;s and needs a keyphasor; the spectral and bearing rules ran at %1 rpm (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="2048"/>
        <source>Bearing defect frequencies at %1 rpm: FTF %2, BPFO %3, BPFI %4, 2x BSF %5 Hz.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="2077"/>
        <source>keyphasor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="2111"/>
        <source>Residual monitor: every probe and order within its threshold (the log agrees with the twin at %1 rpm).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="2116"/>
        <source>twin residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1905"/>
        <source>spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="1907"/>
        <source>%1: ISO 10816-1 zone %2 (%3 mm/s RMS)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="2164"/>
        <source>orbit / full spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="41"/>
        <source>FRF magnitude |H|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="42"/>
        <source>FRF magnitude |H| [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="45"/>
        <source>Amplitude (as in the file)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="46"/>
        <source>Amplitude [%1] (as in the file)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FileSpectra.cpp" line="71"/>
        <source>This log holds no time series, only frequency data (%1).
It is shown in the Spectrum view.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>RunNaming</name>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="17"/>
        <source>Unbalance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="19"/>
        <source>Time response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="21"/>
        <source>Modes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="23"/>
        <source>Campbell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="25"/>
        <source>Critical speeds</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SettingsDialog</name>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="9"/>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="16"/>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="25"/>
        <source>&amp;Displacement unit:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="34"/>
        <source>&amp;Autosave every:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="40"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/SettingsDialog.ui" line="50"/>
        <source>A new language applies to menus at once and to every panel after a restart.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::BodeView</name>
    <message>
        <location filename="../src/views/BodeView.cpp" line="25"/>
        <source>Speed [rpm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/BodeView.cpp" line="49"/>
        <source>Amplitude [%1 0-pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/BodeView.cpp" line="50"/>
        <source>Phase lag [deg]</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::CampbellView</name>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="25"/>
        <source>Spin speed [rpm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="26"/>
        <source>Natural frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="88"/>
        <source>Forward whirl</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="89"/>
        <source>Backward whirl</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="90"/>
        <source>Whirl not determined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="114"/>
        <location filename="../src/views/CampbellView.cpp" line="124"/>
        <source>%1x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="132"/>
        <source>Critical speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="142"/>
        <source>%1 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/CampbellView.cpp" line="143"/>
        <source>%1: %2 rpm</source>
        <translation type="unfinished"></translation>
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
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="302"/>
        <source>Cannot encode the PNG image %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="937"/>
        <source>Reset zoom</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="942"/>
        <source>Export chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="949"/>
        <source>Export failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="952"/>
        <source>Export PNG...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="954"/>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="956"/>
        <source>Export SVG...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="958"/>
        <source>SVG image (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="960"/>
        <source>Export PDF...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="963"/>
        <source>PDF document (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="965"/>
        <source>Export data as CSV...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ChartViewBase.cpp" line="967"/>
        <source>CSV table (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ModeShapeView</name>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="23"/>
        <source>Axial position z [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="62"/>
        <source>Deflection [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="72"/>
        <source> (x plane)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="73"/>
        <source> (y plane)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="111"/>
        <source>FE nodes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ModeShapeView.cpp" line="122"/>
        <source>Bearings, disks, probes</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::OrbitView</name>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="26"/>
        <source>x [µm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="27"/>
        <source>y [µm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="34"/>
        <source>Station:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="87"/>
        <source>all stations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="94"/>
        <source>x (horizontal) [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="95"/>
        <source>y (vertical) [%1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="107"/>
        <source> (filtered)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="107"/>
        <source> (direct)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="127"/>
        <source> keyphasor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/OrbitView.cpp" line="140"/>
        <source>Keyphasor</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::PolarView</name>
    <message>
        <location filename="../src/views/PolarView.cpp" line="23"/>
        <source>Phase lag [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/PolarView.cpp" line="39"/>
        <source>Amplitude [%1 0-pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/PolarView.cpp" line="67"/>
        <source> speed</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ResidualMapView</name>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="25"/>
        <source>Axial position z [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="29"/>
        <source>Relative residual [-]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ResidualMapView.cpp" line="124"/>
        <source>Best position</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ShaftView</name>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="75"/>
        <location filename="../src/views/ShaftView.cpp" line="377"/>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="83"/>
        <source>Playback speed: cycles per second (harmonic) or recorded seconds per second (time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="90"/>
        <source>Amplitude scale: drawn displacement / true displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="99"/>
        <source>Orbit trails</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="103"/>
        <source>Reset view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="110"/>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="112"/>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="284"/>
        <source>The 3D view has no image to export (no OpenGL context?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="285"/>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="329"/>
        <source>   phase %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="360"/>
        <source>   t = %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="363"/>
        <source>   scale x%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="377"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not the 3D view&apos;s module</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The 3D view cannot be shown: its module (VTK) was not found or did not load (%1).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::SpectrumView</name>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="33"/>
        <location filename="../src/views/SpectrumView.cpp" line="133"/>
        <source>Frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="115"/>
        <source>Level [dB re 1 %1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="116"/>
        <source>Amplitude [%1 0-pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="132"/>
        <source>Frequency [Hz] (negative: backward whirl, positive: forward)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="197"/>
        <location filename="../src/views/SpectrumView.cpp" line="206"/>
        <source>%1x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="299"/>
        <source>Log amplitude</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::StripChartView</name>
    <message>
        <location filename="../src/views/StripChartView.cpp" line="22"/>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/StripChartView.cpp" line="30"/>
        <source>%1 [%2]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/StripChartView.cpp" line="66"/>
        <source>%1 threshold</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::TimeTraceView</name>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="57"/>
        <location filename="../src/views/TimeTraceView.cpp" line="212"/>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="58"/>
        <location filename="../src/views/TimeTraceView.cpp" line="170"/>
        <source>Signal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="103"/>
        <source>Displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="105"/>
        <source>Voltage</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="108"/>
        <source>Acceleration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="111"/>
        <source>Velocity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="113"/>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="115"/>
        <source>Force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="31"/>
        <source>Cursor A</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TimeTraceView.cpp" line="31"/>
        <source>Cursor B</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::WaterfallView</name>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="57"/>
        <source>Frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="72"/>
        <source>Source:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="108"/>
        <source>(unnamed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="219"/>
        <source>Colour: amplitude, 0 dB = %1 %2 0-pk, range %3 dB</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="223"/>
        <source>Offset spectra, largest peak = %1 %2 0-pk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="265"/>
        <source>Colour map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/WaterfallView.cpp" line="266"/>
        <source>Offset lines</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench</name>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="52"/>
        <location filename="../src/workbench/BalancingJob.cpp" line="73"/>
        <source>%1: no vector file given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="53"/>
        <source>Trial on plane 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="53"/>
        <source>Trial on plane 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="73"/>
        <source>Reference run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="82"/>
        <source>from the calibration (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="84"/>
        <source>fitted from the trial runs (twin gain %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="85"/>
        <source>as entered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="87"/>
        <source>Angles are on the disk&apos;s hole scale, counted %1 from its 0 deg mark.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="89"/>
        <source>against the rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="90"/>
        <source>with the rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="91"/>
        <source>The keyphasor sees the 0 deg mark at %1 deg (model frame), %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="96"/>
        <source>Trial %1 on %2: %3 g at %4 mm, %5 deg, %6, %7.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="100"/>
        <source>added</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="100"/>
        <source>removed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="101"/>
        <source>left on for the correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="102"/>
        <source>taken off after its run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="104"/>
        <source>The correction is added: screw the masses listed into the holes. To remove material instead, remove the same mass 180 deg away.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingJob.cpp" line="107"/>
        <source>Trial weights left on are part of the correction: do not take them off.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::BalancingPanel</name>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="74"/>
        <source>Balancing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="78"/>
        <source>Method:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="81"/>
        <source>Trial runs (influence coefficients)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="82"/>
        <source>Twin alone (no trial run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="83"/>
        <source>Twin and trial runs (hybrid)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="84"/>
        <source>Calibration shipped with the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="89"/>
        <source>Steps at the rig</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="91"/>
        <source>1. Reference run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="92"/>
        <source>2. Trial weight on plane 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="93"/>
        <source>3. Trial weight on plane 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="94"/>
        <source>4. State to balance (empty: the reference run)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="95"/>
        <source>Vector file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="96"/>
        <source>Run name starts with</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="97"/>
        <source>Trial mass</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="98"/>
        <source>Radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="99"/>
        <source>Angle (hole scale)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="105"/>
        <source>vector table (CSV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="107"/>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="112"/>
        <source>all rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="118"/>
        <source> g</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="120"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="221"/>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="121"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="151"/>
        <source> deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="123"/>
        <source>removed, not added</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="124"/>
        <source>left on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="125"/>
        <source>The trial weight stays on the rotor for the next runs and the correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="138"/>
        <source>Planes and angles</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="143"/>
        <source>Plane 1 (disk):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="143"/>
        <source>Plane 2 (disk):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="145"/>
        <source>Single plane (plane 1 only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="148"/>
        <source>against the rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="149"/>
        <source>with the rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="150"/>
        <source>Hole scale counts:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="152"/>
        <source>Where the keyphasor sees the hole scale&apos;s 0 deg mark, in the model&apos;s frame (from +x towards +y at the keyphasor pulse)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="154"/>
        <source>Keyphasor offset:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="155"/>
        <source>Fit sense and offset from the trial runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="161"/>
        <source>Probes and speeds used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="166"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="264"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="827"/>
        <source>Probe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="166"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="264"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="828"/>
        <source>Speed (rpm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="166"/>
        <source>Use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="166"/>
        <source>Weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="172"/>
        <source>Filled from the state&apos;s vectors after a run.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="176"/>
        <source>Screws and holes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="180"/>
        <source>Screw mass (g)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="193"/>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="194"/>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="220"/>
        <source>Holes per disk:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="222"/>
        <source>Hole radius:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="226"/>
        <source>Holes per plane at most:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="232"/>
        <source>Compute correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="234"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="250"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="795"/>
        <source>Plane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="251"/>
        <source>Unbalance (g mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="252"/>
        <source>Angle (deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="253"/>
        <source>Correction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="254"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="798"/>
        <source>Screws (hole: mass)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="255"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="799"/>
        <source>Residual (g mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="264"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="829"/>
        <source>1X now (um @ lag deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="264"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="830"/>
        <source>1X after (um @ lag deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="343"/>
        <source>Open a vector table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="343"/>
        <source>Vector tables (*.csv *.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="365"/>
        <source>Plane 1 and plane 2 are the same disk.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="378"/>
        <source>Trial %1: the trial mass must be above 0 g.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="393"/>
        <source>Probes and speeds, row %1: the weight &apos;%2&apos; is not a number of 0 or more.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="408"/>
        <source>Screw masses, row %1: &apos;%2&apos; is not a mass above 0 g.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="414"/>
        <source>Screw masses: enter at least one screw mass.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="425"/>
        <source>A computation is running.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="439"/>
        <source>Computing...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="457"/>
        <source>Cancelled; nothing changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="467"/>
        <source>Done: %1 probe vectors, condition number %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="490"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="716"/>
        <source>%1: %2 g at %3 deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="501"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="739"/>
        <source>%1 g mm at %2 deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="505"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="745"/>
        <source>nothing to mount</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="531"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="533"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="758"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="763"/>
        <source>%1 @ %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="569"/>
        <source>ISO 21940-11 at %1 rpm, rotor %2 kg: G %3 before (grade G %4), G %5 after the correction (grade G %6). The standard is for rotors with rigid behaviour: here an indication of the residual unbalance.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="578"/>
        <location filename="../src/workbench/BalancingPanel.cpp" line="706"/>
        <source>Bookkeeping: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="775"/>
        <source>&lt;h2&gt;Balancing&lt;/h2&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="777"/>
        <source>&lt;p&gt;Method: %1. Frame: hole scale counted %2, keyphasor offset %3 deg (%4).&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="796"/>
        <source>Unbalance (g mm @ deg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/BalancingPanel.cpp" line="797"/>
        <source>Correction (g mm @ deg)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ComparePanel</name>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="78"/>
        <source>Probe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="79"/>
        <source>Measured 1x [%1 pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="80"/>
        <source>Model 1x [%1 pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="81"/>
        <source>Error [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="82"/>
        <source>χ = X_true/X_model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="83"/>
        <source>Measured lag [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="84"/>
        <source>Model lag [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="85"/>
        <source>Δ phase [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="93"/>
        <source>Import a log with a keyphasor and probe channels to compare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="124"/>
        <source>Model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="129"/>
        <source>%1 at %2 rpm (%3 revolutions) against the model at the same speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="156"/>
        <source>Residual: model - measured, 1x amplitude [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="157"/>
        <source>error %</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::CriticalSpeedTable</name>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="97"/>
        <source>Speed [rpm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="98"/>
        <source>Order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="99"/>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="100"/>
        <source>Whirl</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="101"/>
        <source>Damping ratio ζ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="102"/>
        <source>Frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="103"/>
        <source>From</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="106"/>
        <source>&amp;Copy (tab-separated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="107"/>
        <source>Click a header to sort; Ctrl+C copies the selected rows (all when none is selected)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/CriticalSpeedTable.cpp" line="142"/>
        <source>mode %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::DiagnosisPage</name>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="61"/>
        <source>&amp;Diagnose</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="68"/>
        <source>Bearing defects (envelope analysis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="93"/>
        <source> % of the twin (at least 2 µm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="101"/>
        <source>Checked: the spectral rules also look for outer-race, inner-race, ball and cage defect lines of this bearing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="110"/>
        <source>Any length unit, the same for the element and the pitch diameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="116"/>
        <source>Rolling elements:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="117"/>
        <source>Element diameter:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="118"/>
        <source>Pitch diameter:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="119"/>
        <source>Contact angle:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="123"/>
        <source> rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="124"/>
        <source>from the keyphasor or the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="126"/>
        <source>Shaft speed for the spectral and bearing rules of a log without a keyphasor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="130"/>
        <source>Residual threshold:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="131"/>
        <source>Shaft speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="132"/>
        <source>Spectral rules on:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="144"/>
        <source>Findings (residual monitor and spectral rules):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="164"/>
        <source>every channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="194"/>
        <source>Bearing defects: %1 (enter the geometry from the bearing&apos;s table, or uncheck the group).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="239"/>
        <source>diagnosis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="257"/>
        <source>The diagnosis of &apos;%1&apos; finished after the log was changed to &apos;%2&apos;; it is not shown. Diagnose again.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="293"/>
        <source>Diagnosis of &apos;%1&apos; at %2 rpm (speed: %3):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="299"/>
        <source>Finding</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="300"/>
        <source>Confidence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="301"/>
        <source>Channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="302"/>
        <source>Frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="303"/>
        <source>Source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="304"/>
        <source>Evidence</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="326"/>
        <source>No finding at %1 rpm: the log agrees with the twin within the thresholds and no spectral rule fired.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="333"/>
        <source>Probe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="334"/>
        <source>Order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="335"/>
        <source>Measured [µm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="336"/>
        <source>Twin [µm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="337"/>
        <source>Residual [µm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="338"/>
        <source>Threshold [µm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="339"/>
        <source>Exceeded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="351"/>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/DiagnosisPage.cpp" line="351"/>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::FaultIdentificationPage</name>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="44"/>
        <source>disk %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="47"/>
        <source>bearing %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="48"/>
        <source>node %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="87"/>
        <source>unbalance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="89"/>
        <source>force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="91"/>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="216"/>
        <source>force and moment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="103"/>
        <source>%1 g mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="157"/>
        <source>The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 µm): the 2x fit describes noise, not a fault.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="194"/>
        <source>1x as an unbalance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="195"/>
        <source>2x as</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="197"/>
        <source>Monte Carlo baseline (thesis), samples per node:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="199"/>
        <source>&amp;Identify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="215"/>
        <source>force (e.g. misalignment)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="274"/>
        <source>Check 1x, 2x or both.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="280"/>
        <source>fault identification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="299"/>
        <source>Order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="300"/>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="301"/>
        <source>Load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="302"/>
        <source>Best z [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="303"/>
        <source>At</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="304"/>
        <source>Magnitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="305"/>
        <source>Angle / phase [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="306"/>
        <source>Relative residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="307"/>
        <source>Equations / evaluations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="309"/>
        <source>Residual map at %1 rpm (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="322"/>
        <source>Monte Carlo (thesis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="322"/>
        <source>least squares</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="337"/>
        <source>%1x Monte Carlo (thesis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="338"/>
        <source>%1x least squares (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="347"/>
        <source> MC</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::FaultsJobStrip</name>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="16"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="62"/>
        <source>Running %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="71"/>
        <source>Done: %1 in %2 ms (CPU %3 ms).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="81"/>
        <source>Failed: %1 (the message is shown on its page).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="109"/>
        <source>Cancelling ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsJobStrip.cpp" line="122"/>
        <source>Cancelled: %1; nothing was changed.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::FaultsPanel</name>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="34"/>
        <source>Load cases</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="35"/>
        <source>Updating</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="36"/>
        <source>Fault identification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="37"/>
        <source>Diagnosis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="39"/>
        <source>The measured run the studies compare the model with (it needs probe channels and a keyphasor)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="42"/>
        <source>Measured log:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPanel.cpp" line="91"/>
        <source>A run produced by the twin itself, not a measurement</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ImportPanel</name>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="36"/>
        <source>&amp;Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="37"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="43"/>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="44"/>
        <source>Choose or drop a log file (.csv .mat .lvm .uff .wav)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="47"/>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="48"/>
        <source>from file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="49"/>
        <source>Sample rate for files that do not state one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="55"/>
        <source>File:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="56"/>
        <source>Sample rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="58"/>
        <source>Channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="59"/>
        <source>File unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="60"/>
        <source>Rate [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="61"/>
        <source>Samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="62"/>
        <source>Role</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="63"/>
        <source>Probe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="64"/>
        <source>Unit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="65"/>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="78"/>
        <source>Stop reading the file; nothing is imported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="113"/>
        <source>Choose a log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="115"/>
        <source>Rig logs (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="172"/>
        <source>Reading %1 was cancelled; nothing was imported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="187"/>
        <source>Import of %1 cancelled; nothing was imported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="209"/>
        <source>no time series</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ImportPanel.cpp" line="211"/>
        <source>%n channel(s)</source>
        <translation>
            <numerusform>%n channel</numerusform>
            <numerusform>%n channels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ImportPanel.cpp" line="213"/>
        <source>%n spectrum/spectra (frequency data)</source>
        <translation>
            <numerusform>%n spectrum (frequency data)</numerusform>
            <numerusform>%n spectra (frequency data)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="239"/>
        <source>unused</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="240"/>
        <source>probe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="241"/>
        <source>keyphasor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ImportPanel.cpp" line="304"/>
        <source>Choose a file first.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::JobRunner</name>
    <message>
        <location filename="../src/workbench/JobRunner.cpp" line="95"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LivePanel</name>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="264"/>
        <source>Replay of a log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="265"/>
        <source>MQTT stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="266"/>
        <source>Sound card input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="267"/>
        <source>Source:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="268"/>
        <source>From:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="269"/>
        <source>Record:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="270"/>
        <source>Estimated unbalance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="271"/>
        <source>Events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="272"/>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="273"/>
        <source> x real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="274"/>
        <source>Any log RotorTwin reads (CSV, MAT, LVM, UFF, WAV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="276"/>
        <source>mqtt://HOST:PORT/TOPIC; blocks as described in docs/live-streaming.md</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="277"/>
        <source> mm per full scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="279"/>
        <source>Channel 1 is the keyphasor; channels 2 and up are probes of this sensitivity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="280"/>
        <source>to file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>learn healthy run for </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="283"/>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="284"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="285"/>
        <source>Holds the display; the session goes on and is still recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="286"/>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="287"/>
        <source>Time traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="287"/>
        <source>Orbits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="287"/>
        <source>Spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="287"/>
        <source>Waterfall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="288"/>
        <source>Bode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="288"/>
        <source>Residuals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="288"/>
        <source>3D shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="288"/>
        <source>Findings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="292"/>
        <source>Not running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="314"/>
        <location filename="../src/workbench/LivePanel.cpp" line="426"/>
        <source>No sound input device was found on this computer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/LivePanel.cpp" line="316"/>
        <source>%n sound input(s) found.</source>
        <translation>
            <numerusform>%n sound input found.</numerusform>
            <numerusform>%n sound inputs found.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="379"/>
        <source>Name the file to record to, or untick Record.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="392"/>
        <source>Name the log to replay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="469"/>
        <source>Starting...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="530"/>
        <source>(not estimated yet)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="542"/>
        <source>Stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LiveSessionWorker</name>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="209"/>
        <source>%1 rpm, %2 revolutions, %3 blocks (%4 lost, %5 late), %6 stall(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="220"/>
        <source>Displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="238"/>
        <source>Waiting for samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="294"/>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="327"/>
        <source>%1 twin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="330"/>
        <source>1X residual |measured - twin|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="332"/>
        <source>Waiting for revolutions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="386"/>
        <source>1X deflection at %1 rpm: measured at the probes, estimated at the disks and bearings, linear between</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="389"/>
        <source>1X deflection at %1 rpm measured at the probes, linear between</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="431"/>
        <source>Building the tracking twin...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="439"/>
        <source>Tracking twin ready: it learns the healthy run for the first %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="444"/>
        <source>no tracking twin (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="453"/>
        <source>Source: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="455"/>
        <source>Recording to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="463"/>
        <source>The session could not start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="480"/>
        <source>Recording stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="525"/>
        <source>Channel %1 is neither the keyphasor nor a displacement probe: shown nowhere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="622"/>
        <source>%1: %2 g mm at %3 deg (std %4 g mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="630"/>
        <source>%1 s: %2 at %3 (onset %4 s): %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="642"/>
        <source>tracking twin: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="655"/>
        <source>Block at %1 s not processed: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LoadCasePage</name>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="41"/>
        <source>both bearings, kxx and kyy (k1 = k2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="42"/>
        <source>bearing 1 (index 0) kxx</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="43"/>
        <source>bearing 2 (index 1) kxx</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="44"/>
        <source>bearing 1 (index 0) kyy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="45"/>
        <source>bearing 2 (index 1) kyy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="70"/>
        <source>&amp;Run study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="71"/>
        <source>Export CSV...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="89"/>
        <location filename="../src/workbench/LoadCasePage.cpp" line="396"/>
        <source>Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="89"/>
        <source>Parameter paths (comma-separated, scaled together)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="89"/>
        <source>Description</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="96"/>
        <source>Checked cases are run; every path of a case is multiplied by the same increment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="100"/>
        <source>Any model parameter path, e.g. bearings/0/kxx_n_per_m, disks/*/mass_kg, materials/0/youngs_modulus_pa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="102"/>
        <source>Add case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="103"/>
        <source>Remove case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="104"/>
        <source>Thesis LC1–LC5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="105"/>
        <source>Factors on the nominal value, separated by commas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="106"/>
        <source>Selected log (1x at its measured speed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="107"/>
        <source>Thesis digest, 20 Hz run (1200 rpm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="108"/>
        <source>None (amplitudes only, at the speed below)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="111"/>
        <source> rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="114"/>
        <source>largest change (any probe)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="125"/>
        <source>Increments:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="126"/>
        <source>Measured run:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="127"/>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="132"/>
        <source>Tornado for:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="160"/>
        <source>Case %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="176"/>
        <source>Export load-case table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="176"/>
        <source>CSV table (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="185"/>
        <source>Table written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="273"/>
        <source>Case &apos;%1&apos; has no parameter path.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="280"/>
        <source>No load case is checked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="290"/>
        <source>Increment &apos;%1&apos; is not a positive number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="297"/>
        <source>No increment given (e.g. 1.05, 1.10, ... 1.30).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="311"/>
        <source>The model has no probes: the study reports the 1x amplitude at each probe (add probes in the Model panel).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="315"/>
        <source>The model has no unbalance: the study scales the model&apos;s unbalance response (add one in the Model panel).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="348"/>
        <source>load-case study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="396"/>
        <source>Factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="400"/>
        <source>%1 [µm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="402"/>
        <source>%1 error [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="412"/>
        <source>baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="457"/>
        <source>Change of 1x amplitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="458"/>
        <source>Sensitivity at %1 rpm (probe with the largest change)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="460"/>
        <source>Sensitivity at %1 rpm, probe %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="496"/>
        <source>No load-case result to export: run the study first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="503"/>
        <location filename="../src/workbench/LoadCasePage.cpp" line="510"/>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::MainWindow</name>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="749"/>
        <source>Balancing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="765"/>
        <source>&amp;Balancing...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="382"/>
        <source>&lt;model as opened&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="692"/>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="708"/>
        <source>About RotorTwin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="709"/>
        <source>&lt;b&gt;RotorTwin&lt;/b&gt; %1&lt;br&gt;Digital-twin workbench for rotor test rigs (Bently Nevada RK 4).&lt;br&gt;GPL-3.0-or-later.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="735"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="736"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="737"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="738"/>
        <source>&amp;Analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="739"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="740"/>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="741"/>
        <source>Time traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="741"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1830"/>
        <source>Orbits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="741"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1831"/>
        <source>Spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="742"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1829"/>
        <source>Bode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="742"/>
        <source>Polar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="742"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1832"/>
        <source>Campbell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="743"/>
        <source>Waterfall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="743"/>
        <source>Mode shapes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="743"/>
        <source>3D shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="746"/>
        <source>Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="746"/>
        <source>Modal identification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="747"/>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="747"/>
        <source>Simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="748"/>
        <source>Compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="748"/>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="749"/>
        <source>Faults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="753"/>
        <source>&amp;Open model...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="754"/>
        <source>&amp;Open project or model...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="755"/>
        <source>&amp;Import log...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="756"/>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="757"/>
        <source>Save project &amp;as...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="758"/>
        <source>Export &amp;report (HTML/PDF)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="759"/>
        <source>&amp;Export current view (PNG/SVG/CSV)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="760"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="761"/>
        <source>&amp;Settings...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="762"/>
        <source>&amp;Run analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="763"/>
        <source>&amp;Cancel analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="764"/>
        <source>&amp;Fault studies...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="766"/>
        <source>&amp;Live...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="767"/>
        <source>&amp;About RotorTwin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="778"/>
        <source>Show %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="782"/>
        <source>Units: displacement %1 pk, speed rpm, frequency Hz, stiffness N/m, damping N s/m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="800"/>
        <source>untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="805"/>
        <source>Model: %1, L = %2 m, %3 disks, %4 bearings, %5 probes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="854"/>
        <source>Opening %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="860"/>
        <source>Opening %1 was cancelled; the model shown is unchanged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="862"/>
        <source>Cannot open model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="912"/>
        <source>Opening %1 and its logs ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="918"/>
        <source>Opening %1 was cancelled; the project shown is unchanged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="934"/>
        <source>Logs not loaded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="954"/>
        <source>Saving %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="963"/>
        <source>Saving was cancelled; %1 is as it was before.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="992"/>
        <source>Reading %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="998"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1021"/>
        <source>Reading %1 was cancelled; nothing was imported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1100"/>
        <source>Reading the autosaved project ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1107"/>
        <source>Recovery cancelled; it is offered again at the next start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1129"/>
        <source>Logs not found: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1138"/>
        <source>Recovered the autosaved project; %1 was not opened over it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1229"/>
        <source>3D view: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1341"/>
        <source>No log yet: File &gt; Import log... (Ctrl+I), or drop a file here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1868"/>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV data (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="920"/>
        <source>Cannot open project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="966"/>
        <source>Cannot save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="974"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1026"/>
        <source>Cannot import log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1085"/>
        <source>Recover unsaved work?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1086"/>
        <source>RotorTwin did not close normally. Recover the project as it was at the last autosave (%1)?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1131"/>
        <source>Recovered the autosaved project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1110"/>
        <source>Recovery failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1321"/>
        <source>Model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1323"/>
        <source>Model response %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="113"/>
        <source>Signal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="117"/>
        <source> (simulated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="166"/>
        <source>%1 measured%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="215"/>
        <source>%1/%2 measured%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1427"/>
        <source>shaft speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1428"/>
        <source>reference speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1487"/>
        <source>%1 model (live)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1529"/>
        <source>%1 measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1553"/>
        <source>%1/%2 model 1x (live)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1590"/>
        <source>Operating deflection at %1 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1596"/>
        <source>1x unbalance response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1612"/>
        <source>normalised</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1614"/>
        <source>Modes at %1 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1625"/>
        <source>mode %1: %2 Hz %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1219"/>
        <source>1x operating deflection at %1 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1704"/>
        <source>mode %1 %2 (live)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1730"/>
        <source>live model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1752"/>
        <source>%1 has no keyphasor: import a log with a keyphasor and probe channels to compare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1753"/>
        <source>No log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1762"/>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1763"/>
        <source>The project has unsaved changes. Save them?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1784"/>
        <source>Open a rotor model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1786"/>
        <source>Rotor models (*.rotor.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1797"/>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1799"/>
        <source>Projects and models (*.rotortwin.json *.rotor.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1807"/>
        <source>Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1807"/>
        <source>RotorTwin projects (*.rotortwin.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1839"/>
        <source>Export report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1839"/>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1844"/>
        <source>Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1846"/>
        <source>Report written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1856"/>
        <source>Export 3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1856"/>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1858"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1881"/>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1866"/>
        <source>Export view</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ModalPanel</name>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="50"/>
        <source>also damping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="51"/>
        <source>&amp;Identify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="52"/>
        <source>&amp;Accept into model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="64"/>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="72"/>
        <source> kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="73"/>
        <source>Mass for k = (2π fn)² m and c = 2 m ζ (2π fn); an equivalent value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="83"/>
        <source>Checked: the bearing&apos;s damping c = 2 m ζ ωn is set too; unchecked: only its stiffness k = m ωn²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="86"/>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="86"/>
        <source>fn [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="86"/>
        <source>ζ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="86"/>
        <source>k [N/m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="86"/>
        <source>c [N s/m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="97"/>
        <source>Hammer test log:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="98"/>
        <source>Channel:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="103"/>
        <source>Band:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="104"/>
        <source>Mass:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="109"/>
        <source>Into bearing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="149"/>
        <source>(project only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="193"/>
        <source>Import a hammer-test log first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="227"/>
        <source>Decay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="262"/>
        <source>peak + half power</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="276"/>
        <source>log decrement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="280"/>
        <location filename="../src/workbench/ModalPanel.cpp" line="312"/>
        <source>Stabilisation diagram (LSCF)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="287"/>
        <source>stable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="291"/>
        <source>not stable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="301"/>
        <source>Frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="304"/>
        <source>Model order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="314"/>
        <source>LSCF stable pole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="317"/>
        <source>Stabilisation diagram: needs complex data (a decay or an FRF); this spectrum is magnitude only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="326"/>
        <source>Identification failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="331"/>
        <source>No peak found in the band.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ModalPanel.cpp" line="332"/>
        <source>%n result(s); select one and accept it.</source>
        <translation>
            <numerusform>%n result; select it and accept it.</numerusform>
            <numerusform>%n results; select one and accept it.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="357"/>
        <source>No equivalent stiffness and damping: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="381"/>
        <source>Select a result to accept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="425"/>
        <source>Identified %1 = %2 N/m and %3 = %4 N s/m into %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="431"/>
        <source>Identified %1 = %2 N/m into %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="438"/>
        <source>Rejected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="443"/>
        <source> This result has no damping ratio: the damping was left as it was.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="445"/>
        <source> The damping was left as it was.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="447"/>
        <source>Accepted fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ModelEditorPanel</name>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Disks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Bearings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Probes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="68"/>
        <source>Unbalances</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="82"/>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="83"/>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="208"/>
        <source>Length [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="209"/>
        <source>Outer Ø start [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="210"/>
        <source>Outer Ø end [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="211"/>
        <source>Inner Ø start [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="212"/>
        <source>Inner Ø end [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="213"/>
        <source>Material</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="230"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="245"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="261"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="266"/>
        <source>Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="231"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="246"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="262"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="267"/>
        <source>Position [m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="232"/>
        <source>Mass [kg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="233"/>
        <source>Ip [kg m²]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="234"/>
        <source>Id [kg m²]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="263"/>
        <source>Angle [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="268"/>
        <source>m e [kg m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="269"/>
        <source>Phase [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="342"/>
        <source>%1: &quot;%2&quot; is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="347"/>
        <source>Set %1 of %2 %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="356"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="407"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="438"/>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="520"/>
        <source>Rejected: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="404"/>
        <source>Add to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="435"/>
        <source>Remove from %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="481"/>
        <source>No bearing to tune</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="487"/>
        <source>Live tuning: bearing &quot;%1&quot;%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="489"/>
        <source> (tabulated: the whole table scales)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelEditorPanel.cpp" line="515"/>
        <source>Tune %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::RotorSchematicWidget</name>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="37"/>
        <source>Click a section, disk, bearing, probe or unbalance to edit it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="185"/>
        <source>No shaft sections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RotorSchematicWidget.cpp" line="280"/>
        <source>%1 nodes, L = %2 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::SimulationPanel</name>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="44"/>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="45"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="63"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="86"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="87"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="88"/>
        <source> rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="75"/>
        <source>Constant speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="76"/>
        <source>Ramp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="89"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="93"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="91"/>
        <source> N m s/rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="92"/>
        <source> N m/rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="94"/>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="105"/>
        <source>Proportional gain of the motor speed controller; Kp = Ki = 0 designs both from the drive inertia for a 2 Hz closed loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="113"/>
        <source>Double-click to rename; checked runs are drawn in the views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="114"/>
        <source>Remove run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="118"/>
        <source>Analysis:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="119"/>
        <source>Speed from:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="120"/>
        <source>Speed to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="121"/>
        <source>Speed steps:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="122"/>
        <source>Operating speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="123"/>
        <source>Modes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="124"/>
        <source>Reference:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="125"/>
        <source>Reference speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="126"/>
        <source>Ramp from:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="127"/>
        <source>Ramp to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="128"/>
        <source>Ramp time:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="129"/>
        <source>Kp:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="130"/>
        <source>Ki:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="131"/>
        <source>Duration:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="132"/>
        <source>Sample rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="141"/>
        <source>Runs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="242"/>
        <source>Speed to must be above speed from.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="251"/>
        <source>Running %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="295"/>
        <source>Cancelling ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="307"/>
        <source>Cancelled; nothing was added.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="313"/>
        <source>Failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="328"/>
        <source>Done in %1 ms.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QPlatformTheme</name>
    <message>
        <source>OK</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Yes to &amp;All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;No</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N&amp;o to All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Abort</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Retry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ignore</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Discard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore Defaults</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::TornadoView</name>
    <message>
        <source>low</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>high</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::UpdatingPage</name>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="52"/>
        <source>&amp;Run update</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="53"/>
        <source>Apply to model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="70"/>
        <source>Checked parameters are fitted (log-parametrised, so they stay positive)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="72"/>
        <source>another parameter path, e.g. disks/*/mass_kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="73"/>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="74"/>
        <source>Target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="74"/>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="74"/>
        <source>Weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="78"/>
        <source>One undoable model edit (Ctrl+Z restores the model)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="87"/>
        <source>Parameters:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="96"/>
        <source>Targets (identified modes, measured 1x vectors):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="106"/>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="107"/>
        <source>Correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="108"/>
        <source>Residuals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="197"/>
        <source>%1 — cannot be fitted: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="206"/>
        <source>Not in this model, left out: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="248"/>
        <source>Natural frequency (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="249"/>
        <source>%1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="255"/>
        <source>Damping ratio of the %1 Hz mode (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="265"/>
        <source>1x vector at %1 (selected log)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="266"/>
        <source>from the log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="283"/>
        <source>No parameter is checked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="296"/>
        <source>The weight of &apos;%1&apos; is not a positive number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="325"/>
        <source>No target is checked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="333"/>
        <source>The model has no unbalance: 1x vector targets compare the model&apos;s unbalance response with the log (add one, or uncheck them).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="342"/>
        <source>model update</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="345"/>
        <source>Cancelling: the optimiser stops at its next model evaluation; the previous result stays ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="349"/>
        <source>Cancelled: %1 after %2 iteration(s); the previous result stays.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="434"/>
        <source>iteration %1 of at most %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="435"/>
        <source>Running model update: iteration %1 (at most %2), cost %3 (start %4) ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="452"/>
        <source>%1 µm ∠%2° at %3 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="466"/>
        <source>Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="467"/>
        <source>Initial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="468"/>
        <source>Updated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="469"/>
        <source>Change [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="470"/>
        <source>Std dev</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="471"/>
        <source>Std dev [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="472"/>
        <source>Identifiable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="487"/>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="487"/>
        <source>NO</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="520"/>
        <source>Residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="520"/>
        <source>Before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="520"/>
        <source>After</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="533"/>
        <source>cost |r|²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="539"/>
        <source>%1 after %2 iterations; cost %3 → %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="540"/>
        <source>Converged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="540"/>
        <source>Not converged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="545"/>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="556"/>
        <source>The model changed after the update ran; run the update again before applying it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="563"/>
        <source>Model updating: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="571"/>
        <source>The updated model is not valid; nothing was changed:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="573"/>
        <source>Applied to the model (Edit &gt; Undo restores it).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
