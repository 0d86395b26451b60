<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>AnalysisJobs</name>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="265"/>
        <source>The model has no drive (/drive: motor inertia and coupling): a time response with speed control needs one. Add it in the model file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="270"/>
        <source>Kp must be zero or positive (it is %1 N m s/rad).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="274"/>
        <source>Ki must be zero or positive (it is %1 N m/rad).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="240"/>
        <source>Duration must be above 0 s (it is %1 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="243"/>
        <source>Sample rate must be above 0 Hz (it is %1 Hz).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="247"/>
        <source>Duration times sample rate gives %1 samples; at most 2000000 are kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="282"/>
        <source>Ramp time must be above 0 s (it is %1 s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="286"/>
        <source>Ramp from and Ramp to must be zero or positive speeds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="290"/>
        <source>Reference speed must be zero or positive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="298"/>
        <source>Operating speed must be zero or positive.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="302"/>
        <source>Sample rate must give at least 4 samples per revolution: at %1 rpm at least %2 Hz.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="310"/>
        <source>Crack depth must be above 0 and below 1 (a/D, it is %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="315"/>
        <source>Crack at must lie on the shaft, between 0 m and %1 m (it is %2 m).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="327"/>
        <source>Unbalance response sweep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="330"/>
        <source>Time response with speed control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="333"/>
        <source>Modes at the operating speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="336"/>
        <source>Campbell diagram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="339"/>
        <source>Critical speeds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisJobs.cpp" line="342"/>
        <source>Time response at constant speed</source>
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
        <location filename="../src/workbench/ComparePanel.cpp" line="40"/>
        <source>%1: unit &quot;%2&quot; is not a length; map it with a scale to mm or m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="103"/>
        <source>%1 is a table of measured 1X vectors (speed, amplitude and phase per row; RotorTwin reads it with its layout &quot;%2&quot;), not a log of samples over time, so there is nothing to import as a log and no sample rate to enter. To see the model against it, name it in the &quot;measurements&quot; list of the model file and open that model, as models/rk4-two-disk-fitted.rotor.json does with its copy of the RK 4 campaign&apos;s tables. To balance with it, choose it as a vector table in Analysis &gt; Balancing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="117"/>
        <source>. Enter the sample rate in the Sample rate field above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="118"/>
        <source>. Import the file through the Import panel and enter its sample rate there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="122"/>
        <source>. Nothing was imported; copy the file again from where it was recorded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="140"/>
        <source>Channel %1: the scale must be a finite, non-zero number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="150"/>
        <source>Channel %1: the model has no probe named &quot;%2&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="153"/>
        <source>Channel %1: probe %2 is already mapped to another channel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LogLoader.cpp" line="158"/>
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
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="126"/>
        <source>every bearing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="74"/>
        <source>The model has no probes: add the rig&apos;s probes in the Model panel (the measured vectors are compared probe by probe).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="77"/>
        <source>No log loaded: import a run with probe channels and a keyphasor (File &gt; Import log).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="81"/>
        <source>Log &apos;%1&apos; is no longer loaded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="83"/>
        <source>Log &apos;%1&apos; has no keyphasor channel: map one in the Import panel (the 1x and 2x vectors need the shaft angle).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultsPageSupport.cpp" line="90"/>
        <source>Log &apos;%1&apos; has no channel mapped to a model probe: map the probe channels in the Import panel.</source>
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
    <name>QPlatformTheme</name>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="14"/>
        <source>OK</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="15"/>
        <source>Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="16"/>
        <source>Save All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="17"/>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="18"/>
        <source>&amp;Yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="19"/>
        <source>Yes to &amp;All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="20"/>
        <source>&amp;No</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="21"/>
        <source>N&amp;o to All</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="22"/>
        <source>Abort</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="23"/>
        <source>Retry</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="24"/>
        <source>Ignore</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="25"/>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="26"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="27"/>
        <source>Discard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="28"/>
        <source>Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="29"/>
        <source>Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="30"/>
        <source>Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/QtStandardTexts.cpp" line="31"/>
        <source>Restore Defaults</source>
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
        <source>Constant-speed response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="23"/>
        <source>Modes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="25"/>
        <source>Campbell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/RunNaming.cpp" line="27"/>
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
        <location filename="../src/views/BodeView.cpp" line="58"/>
        <source>Amplitude [%1 0-pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/BodeView.cpp" line="59"/>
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
        <location filename="../src/views/PolarView.cpp" line="70"/>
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
    <name>rotortwin::views::ShaftFrameRenderer</name>
    <message>
        <location filename="../src/views/ShaftFrameRenderer.cpp" line="66"/>
        <location filename="../src/views/ShaftFrameRenderer.cpp" line="106"/>
        <source>The 3D view could not be drawn: no OpenGL on this display</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftFrameRenderer.cpp" line="102"/>
        <source>The 3D view could not be drawn at %1 x %2 pixels: the OpenGL driver did not return the image (tried twice)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::ShaftView</name>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="33"/>
        <location filename="../src/views/ShaftView.cpp" line="246"/>
        <source>Play</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="41"/>
        <source>Playback speed: cycles per second (harmonic) or recorded seconds per second (time)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="48"/>
        <source>Amplitude scale: drawn displacement / true displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="57"/>
        <source>Orbit trails</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="61"/>
        <source>Reset view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="69"/>
        <source>Speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="71"/>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="218"/>
        <source>The 3D view has no image to export (no OpenGL context?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="219"/>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="229"/>
        <source>   phase %1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="234"/>
        <source>   t = %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="237"/>
        <source>   scale x%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftView.cpp" line="246"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftRenderBackend.cpp" line="59"/>
        <source>%1 is not the 3D view&apos;s module</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ShaftRenderBackend.cpp" line="63"/>
        <source>The 3D view cannot be shown: its module (VTK) was not found or did not load (%1).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::views::SpectrumView</name>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="33"/>
        <location filename="../src/views/SpectrumView.cpp" line="134"/>
        <source>Frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="116"/>
        <source>Level [dB re 1 %1]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="117"/>
        <source>Amplitude [%1 0-pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="133"/>
        <source>Frequency [Hz] (negative: backward whirl, positive: forward)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="201"/>
        <location filename="../src/views/SpectrumView.cpp" line="210"/>
        <source>%1x</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/SpectrumView.cpp" line="358"/>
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
    <name>rotortwin::views::ThreadedShaftView</name>
    <message>
        <location filename="../src/views/ThreadedShaftView.cpp" line="71"/>
        <source>Left drag: turn; wheel: zoom; double-click: reset the view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ThreadedShaftView.cpp" line="162"/>
        <source>   scale x%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/ThreadedShaftView.cpp" line="432"/>
        <source>Preparing the 3D view: its first OpenGL render runs on a thread of its own (about a second with software OpenGL); the session goes on meanwhile.</source>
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
    <name>rotortwin::views::TornadoView</name>
    <message>
        <location filename="../src/views/TornadoView.cpp" line="51"/>
        <location filename="../src/views/TornadoView.cpp" line="109"/>
        <source>low</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/views/TornadoView.cpp" line="52"/>
        <location filename="../src/views/TornadoView.cpp" line="110"/>
        <source>high</source>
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
    <name>rotortwin::workbench::AttachedMeasurementLoader</name>
    <message>
        <location filename="../src/workbench/AttachedMeasurements.cpp" line="85"/>
        <source>%1 measured (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AttachedMeasurements.cpp" line="102"/>
        <source>%1: no run-up and no probe pair of this model in it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AttachedMeasurements.cpp" line="106"/>
        <source>%1 (%2 vectors: %3)</source>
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
        <location filename="../src/workbench/ComparePanel.cpp" line="70"/>
        <source>Probe</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="71"/>
        <source>Measured 1x [%1 pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="72"/>
        <source>Model 1x [%1 pk]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="73"/>
        <source>Error [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="74"/>
        <source>χ = X_true/X_model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="75"/>
        <source>Measured lag [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="76"/>
        <source>Model lag [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="77"/>
        <source>Δ phase [°]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="85"/>
        <source>Import a log with a keyphasor and probe channels to compare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="116"/>
        <source>Model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="121"/>
        <source>%1 at %2 rpm (%3 revolutions) against the model at the same speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="148"/>
        <source>Residual: model - measured, 1x amplitude [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ComparePanel.cpp" line="149"/>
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
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="35"/>
        <source>disk %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="38"/>
        <source>bearing %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="39"/>
        <source>node %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="47"/>
        <source>unbalance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="49"/>
        <source>force</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="51"/>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="116"/>
        <source>force and moment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="63"/>
        <source>%1 g mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="201"/>
        <source>The measured 2x (at most %1 µm) is below 1 % of the 1x (%2 µm): the 2x fit describes noise, not a fault.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="94"/>
        <source>1x as an unbalance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="95"/>
        <source>2x as</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="97"/>
        <source>Monte Carlo baseline (thesis), samples per node:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="99"/>
        <source>&amp;Identify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="115"/>
        <source>force (e.g. misalignment)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="175"/>
        <source>Check 1x, 2x or both.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="181"/>
        <source>fault identification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="220"/>
        <source>Order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="221"/>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="222"/>
        <source>Load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="223"/>
        <source>Best z [mm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="224"/>
        <source>At</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="225"/>
        <source>Magnitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="226"/>
        <source>Angle / phase [deg]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="227"/>
        <source>Relative residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="228"/>
        <source>Equations / evaluations</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="230"/>
        <source>Residual map at %1 rpm (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="243"/>
        <source>Monte Carlo (thesis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="243"/>
        <source>least squares</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="258"/>
        <source>%1x Monte Carlo (thesis)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="259"/>
        <source>%1x least squares (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/FaultIdentificationPage.cpp" line="268"/>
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
        <location filename="../src/workbench/JobRunner.cpp" line="101"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LivePanel</name>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="258"/>
        <source>Replay of a log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="259"/>
        <source>MQTT stream</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="260"/>
        <source>Sound card input</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="261"/>
        <source>Source:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="262"/>
        <source>From:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="263"/>
        <source>Record:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="264"/>
        <source>Estimated unbalance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="265"/>
        <source>Events</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="266"/>
        <source>Browse...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="267"/>
        <source> x real time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="268"/>
        <source>Any log RotorTwin reads (CSV, MAT, LVM, UFF, WAV)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="270"/>
        <source>mqtt://HOST:PORT/TOPIC; blocks as described in docs/live-streaming.md</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="271"/>
        <source> mm per full scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="273"/>
        <source>Channel 1 is the keyphasor; channels 2 and up are probes of this sensitivity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="274"/>
        <source>to file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="275"/>
        <source>learn healthy run for </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="276"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="277"/>
        <source>Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="278"/>
        <source>Pause</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="279"/>
        <source>Holds the display; the session goes on and is still recorded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="280"/>
        <source>Stop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>Time traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>Orbits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>Spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="281"/>
        <source>Waterfall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source>Bode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source>Residuals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source>3D shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="282"/>
        <source>Findings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="286"/>
        <source>Not running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="308"/>
        <location filename="../src/workbench/LivePanel.cpp" line="412"/>
        <source>No sound input device was found on this computer.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/LivePanel.cpp" line="310"/>
        <source>%n sound input(s) found.</source>
        <translation>
            <numerusform>%n sound input found.</numerusform>
            <numerusform>%n sound inputs found.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="373"/>
        <source>Name the file to record to, or untick Record.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="386"/>
        <source>Name the log to replay.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="456"/>
        <source>Starting...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="518"/>
        <source>(not estimated yet)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LivePanel.cpp" line="540"/>
        <source>Stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LiveSessionWorker</name>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="229"/>
        <source>%1 rpm, %2 revolutions, %3 blocks (%4 lost, %5 late), %6 stall(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="240"/>
        <source>Displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="258"/>
        <source>Waiting for samples</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="314"/>
        <source>Time [s]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="347"/>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="355"/>
        <source>%1 twin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="358"/>
        <source>1X residual |measured - twin|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="360"/>
        <source>Waiting for revolutions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="415"/>
        <source>1X deflection at %1 rpm: measured at the probes, estimated at the disks and bearings, linear between</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="418"/>
        <source>1X deflection at %1 rpm measured at the probes, linear between</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="460"/>
        <source>Building the tracking twin...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="478"/>
        <source>Tracking twin ready: it learns the healthy run for the first %1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="471"/>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="481"/>
        <source>no tracking twin (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="494"/>
        <source>Source: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="496"/>
        <source>Recording to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="504"/>
        <source>The session could not start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="521"/>
        <source>Recording stopped: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="596"/>
        <source>Channel %1 is neither the keyphasor nor a displacement probe: shown nowhere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="679"/>
        <source>%1: %2 g mm at %3 deg (std %4 g mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="687"/>
        <source>%1 s: %2 at %3 (onset %4 s): %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LiveSessionWorker.cpp" line="708"/>
        <source>Block at %1 s not processed: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::LoadCasePage</name>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="42"/>
        <source>both bearings, kxx and kyy (k1 = k2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="43"/>
        <source>bearing 1 (index 0) kxx</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="44"/>
        <source>bearing 2 (index 1) kxx</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="45"/>
        <source>bearing 1 (index 0) kyy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="46"/>
        <source>bearing 2 (index 1) kyy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="64"/>
        <source>&amp;Run study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="65"/>
        <source>Export CSV...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="83"/>
        <location filename="../src/workbench/LoadCasePage.cpp" line="374"/>
        <source>Case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="83"/>
        <source>Parameter paths (comma-separated, scaled together)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="83"/>
        <source>Description</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="90"/>
        <source>Checked cases are run; every path of a case is multiplied by the same increment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="94"/>
        <source>Any model parameter path, e.g. bearings/0/kxx_n_per_m, disks/*/mass_kg, materials/0/youngs_modulus_pa</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="96"/>
        <source>Add case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="97"/>
        <source>Remove case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="98"/>
        <source>Thesis LC1–LC5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="99"/>
        <source>Factors on the nominal value, separated by commas</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="100"/>
        <source>Selected log (1x at its measured speed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="101"/>
        <source>Thesis digest, 20 Hz run (1200 rpm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="102"/>
        <source>None (amplitudes only, at the speed below)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="105"/>
        <source> rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="108"/>
        <source>largest change (any probe)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="119"/>
        <source>Increments:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="120"/>
        <source>Measured run:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="121"/>
        <source>Speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="126"/>
        <source>Tornado for:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="154"/>
        <source>Case %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="170"/>
        <source>Export load-case table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="170"/>
        <source>CSV table (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="179"/>
        <source>Table written to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="267"/>
        <source>Case &apos;%1&apos; has no parameter path.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="274"/>
        <source>No load case is checked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="284"/>
        <source>Increment &apos;%1&apos; is not a positive number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="291"/>
        <source>No increment given (e.g. 1.05, 1.10, ... 1.30).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="305"/>
        <source>The model has no probes: the study reports the 1x amplitude at each probe (add probes in the Model panel).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="309"/>
        <source>The model has no unbalance: the study scales the model&apos;s unbalance response (add one in the Model panel).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="342"/>
        <source>load-case study</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="374"/>
        <source>Factor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="378"/>
        <source>%1 [µm]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="380"/>
        <source>%1 error [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="390"/>
        <source>baseline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="435"/>
        <source>Change of 1x amplitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="436"/>
        <source>Sensitivity at %1 rpm (probe with the largest change)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="438"/>
        <source>Sensitivity at %1 rpm, probe %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="474"/>
        <source>No load-case result to export: run the study first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/LoadCasePage.cpp" line="481"/>
        <location filename="../src/workbench/LoadCasePage.cpp" line="488"/>
        <source>Cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::MainWindow</name>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="760"/>
        <source>Balancing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="776"/>
        <source>&amp;Balancing...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="404"/>
        <source>&lt;model as opened&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/AnalysisReactions.cpp" line="37"/>
        <source>Live</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MenuReactions.cpp" line="76"/>
        <source>About RotorTwin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MenuReactions.cpp" line="77"/>
        <source>&lt;b&gt;RotorTwin&lt;/b&gt; %1&lt;br&gt;Digital-twin workbench for rotor test rigs (Bently Nevada RK 4).&lt;br&gt;GPL-3.0-or-later.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="746"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="747"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="748"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="749"/>
        <source>&amp;Analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="750"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="751"/>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="752"/>
        <source>Time traces</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="752"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1380"/>
        <source>Orbits</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="752"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1381"/>
        <source>Spectrum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="753"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1379"/>
        <source>Bode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="753"/>
        <source>Polar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="753"/>
        <location filename="../src/workbench/MainWindow.cpp" line="1382"/>
        <source>Campbell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="754"/>
        <source>Waterfall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="754"/>
        <source>Mode shapes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="754"/>
        <source>3D shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="757"/>
        <source>Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="757"/>
        <source>Modal identification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="758"/>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="758"/>
        <source>Simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="759"/>
        <source>Compare</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="759"/>
        <source>History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="760"/>
        <source>Faults</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="764"/>
        <source>&amp;Open model...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="765"/>
        <source>&amp;Open project or model...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="766"/>
        <source>&amp;Import log...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="767"/>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="768"/>
        <source>Save project &amp;as...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="769"/>
        <source>Export &amp;report (HTML/PDF)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="770"/>
        <source>&amp;Export current view (PNG/SVG/CSV)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="771"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="772"/>
        <source>&amp;Settings...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="773"/>
        <source>&amp;Run analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="774"/>
        <source>&amp;Cancel analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="775"/>
        <source>&amp;Fault studies...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="777"/>
        <source>&amp;Live...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="778"/>
        <source>&amp;About RotorTwin</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="789"/>
        <source>Show %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="793"/>
        <source>Units: displacement %1 pk, speed rpm, frequency Hz, stiffness N/m, damping N s/m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="811"/>
        <source>untitled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="816"/>
        <source>Model: %1, L = %2 m, %3 disks, %4 bearings, %5 probes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1340"/>
        <source>Measurement not shown: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1346"/>
        <source>Measured beside the model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="166"/>
        <source>Opening %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="168"/>
        <source>Opening %1 was cancelled; the model shown is unchanged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="169"/>
        <source>Cannot open model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="186"/>
        <source>Opening %1 and its logs ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="188"/>
        <source>Opening %1 was cancelled; the project shown is unchanged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="203"/>
        <source>Logs not loaded: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="220"/>
        <source>Saving %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="226"/>
        <source>Saving was cancelled; %1 is as it was before.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="860"/>
        <source>Reading %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="866"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="889"/>
        <source>Reading %1 was cancelled; nothing was imported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="968"/>
        <source>Reading the autosaved project ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="975"/>
        <source>Recovery cancelled; it is offered again at the next start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="997"/>
        <source>Logs not found: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1006"/>
        <source>Recovered the autosaved project; %1 was not opened over it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1098"/>
        <source>3D view: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1218"/>
        <source>No log yet: File &gt; Import log... (Ctrl+I), or drop a file here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="69"/>
        <source>PNG image (*.png);;SVG image (*.svg);;PDF document (*.pdf);;CSV data (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="189"/>
        <source>Cannot open project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="227"/>
        <source>Cannot save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="234"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="894"/>
        <source>Cannot import log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="953"/>
        <source>Recover unsaved work?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="954"/>
        <source>RotorTwin did not close normally. Recover the project as it was at the last autosave (%1)?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="999"/>
        <source>Recovered the autosaved project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="978"/>
        <source>Recovery failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1198"/>
        <source>Model: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1200"/>
        <source>Model response %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="114"/>
        <source>Signal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="118"/>
        <source> (simulated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="167"/>
        <source>%1 measured%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="216"/>
        <source>%1/%2 measured%3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="430"/>
        <source>shaft speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="434"/>
        <source>reference speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="85"/>
        <source>%1 model (live)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="94"/>
        <source>%1 model + runout (live)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="140"/>
        <source>%1 measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="166"/>
        <source>%1/%2 model 1x (live)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ModelViewData.cpp" line="185"/>
        <source>%1/%2 measured 1x at %3 rpm (%4, %n acquisition(s))</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="218"/>
        <source>Operating deflection at %1 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="224"/>
        <source>1x unbalance response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="238"/>
        <source>normalised</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="240"/>
        <source>Modes at %1 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="249"/>
        <source>mode %1: %2 Hz %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="420"/>
        <source>crack open fraction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1088"/>
        <source>1x operating deflection at %1 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="309"/>
        <source>mode %1 %2 (live)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModelViewData.cpp" line="352"/>
        <source>live model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1361"/>
        <source>%1 has no keyphasor: import a log with a keyphasor and probe channels to compare.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/MainWindow.cpp" line="1362"/>
        <source>No log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="244"/>
        <source>Unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="245"/>
        <source>The project has unsaved changes. Save them?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="113"/>
        <source>Open a rotor model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="115"/>
        <source>Rotor models (*.rotor.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="123"/>
        <source>Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="125"/>
        <source>Projects and models (*.rotortwin.json *.rotor.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="284"/>
        <source>Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ProjectFileReactions.cpp" line="286"/>
        <source>RotorTwin projects (*.rotortwin.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="33"/>
        <source>Export report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="33"/>
        <source>PDF (*.pdf);;HTML (*.html)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="38"/>
        <source>Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="40"/>
        <source>Report written to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="57"/>
        <source>Export 3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="57"/>
        <source>PNG image (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="59"/>
        <location filename="../src/workbench/ExportReactions.cpp" line="82"/>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ExportReactions.cpp" line="67"/>
        <source>Export view</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::ModalPanel</name>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="86"/>
        <source>also damping</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="88"/>
        <source>&amp;Identify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="89"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="90"/>
        <source>&amp;Accept into model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="103"/>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="108"/>
        <source>automatic (what the data supports best)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="111"/>
        <source>LSCF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="112"/>
        <source>log decrement (a decay)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="113"/>
        <source>damped sine fit (a decay)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="124"/>
        <source> kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="125"/>
        <source>Mass for k = (2π fn)² m and c = 2 m ζ (2π fn); an equivalent value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="135"/>
        <source>Checked: the bearing&apos;s damping c = 2 m ζ ωn is set too; unchecked: only its stiffness k = m ωn²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>Method</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>fn [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>ζ</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>k [N/m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="138"/>
        <source>c [N s/m]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="149"/>
        <source>Hammer test log:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="150"/>
        <source>Channel:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="155"/>
        <source>Band:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="156"/>
        <source>Method:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="157"/>
        <source>Mass:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="162"/>
        <source>Into bearing:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="204"/>
        <source>(project only)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="220"/>
        <source>Identification cancelled; nothing was changed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="257"/>
        <source>Import a hammer-test log first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="263"/>
        <source>This log has no channel to identify.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="272"/>
        <source>Identifying %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="337"/>
        <source>Decay</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="408"/>
        <source>Stabilisation diagram: choose the method LSCF</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="415"/>
        <source>No mode found in the band.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="46"/>
        <location filename="../src/workbench/ModalPanel.cpp" line="109"/>
        <source>peak + half power</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="44"/>
        <location filename="../src/workbench/ModalPanel.cpp" line="110"/>
        <source>peak</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="48"/>
        <source>log decrement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="50"/>
        <source>damped sine fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="370"/>
        <source>Stabilisation diagram (LSCF)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="372"/>
        <source>stable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="376"/>
        <source>not stable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="392"/>
        <source>Frequency [Hz]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="395"/>
        <source>Model order</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="52"/>
        <source>LSCF stable pole</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="406"/>
        <source>Stabilisation diagram: needs complex data (a decay or an FRF); this spectrum is magnitude only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="295"/>
        <source>Identification failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../src/workbench/ModalPanel.cpp" line="416"/>
        <source>%n result(s); select one and accept it.</source>
        <translation>
            <numerusform>%n result; select it and accept it.</numerusform>
            <numerusform>%n results; select one and accept it.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="440"/>
        <source>No equivalent stiffness and damping: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="464"/>
        <source>Select a result to accept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="508"/>
        <source>Identified %1 = %2 N/m and %3 = %4 N s/m into %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="514"/>
        <source>Identified %1 = %2 N/m into %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="521"/>
        <source>Rejected: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="526"/>
        <source> This result has no damping ratio: the damping was left as it was.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="528"/>
        <source> The damping was left as it was.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/ModalPanel.cpp" line="530"/>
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
        <location filename="../src/workbench/SimulationPanel.cpp" line="48"/>
        <source>Rotor weight as a load</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="49"/>
        <source>Breathing crack</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="52"/>
        <source>&amp;Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="53"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="54"/>
        <source>Open run...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="55"/>
        <source>Export run...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="73"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="96"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="97"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="98"/>
        <source> rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="85"/>
        <source>Constant speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="86"/>
        <source>Ramp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="99"/>
        <location filename="../src/workbench/SimulationPanel.cpp" line="103"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="101"/>
        <source> N m s/rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="102"/>
        <source> N m/rad</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="104"/>
        <source> Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="105"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="117"/>
        <source>Proportional gain of the motor speed controller; Kp = Ki = 0 designs both from the drive inertia for a 2 Hz closed loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="121"/>
        <source>Adds the weight -g M (g = 9.80665 m/s^2, along -y) as a constant load: the shaft sags and the probes read the static deflection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="124"/>
        <source>A transverse crack that opens and closes with the shaft&apos;s bending (hinge model): the whole model is integrated by Newmark</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="126"/>
        <source>Crack depth over shaft diameter, a/D (0 &lt; a/D &lt; 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="132"/>
        <source>Double-click to rename; checked runs are drawn in the views</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="133"/>
        <source>Remove run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="139"/>
        <source>Analysis:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="141"/>
        <source>Speed from:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="142"/>
        <source>Speed to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="143"/>
        <source>Speed steps:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="144"/>
        <source>Operating speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="145"/>
        <source>Modes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="146"/>
        <source>Reference:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="147"/>
        <source>Reference speed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="148"/>
        <source>Ramp from:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="149"/>
        <source>Ramp to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="150"/>
        <source>Ramp time:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="151"/>
        <source>Kp:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="152"/>
        <source>Ki:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="153"/>
        <source>Duration:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="154"/>
        <source>Sample rate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="157"/>
        <source>Crack at:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="158"/>
        <source>Crack depth a/D:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="167"/>
        <source>Runs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="177"/>
        <source>Add a run from a run document: the JSON answer of rotortwin-cli modal, campbell, critical-speeds, unbalance or simulate, or a run exported here</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="180"/>
        <source>Save the selected run as a run document, which rotortwin-cli and other projects read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="221"/>
        <source>Open a run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="221"/>
        <source>Run documents (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="233"/>
        <source>Select the run to export in the list.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="237"/>
        <source>Export run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="237"/>
        <source>Run documents (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="330"/>
        <source>Speed to must be above speed from.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="338"/>
        <source>Running %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="402"/>
        <source>Reading %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="407"/>
        <source>Run not opened: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="411"/>
        <source>Opened %1 as a run.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="423"/>
        <source>Writing %1 ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="437"/>
        <source>Run not exported: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="440"/>
        <source>Exported %1 to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="197"/>
        <source>Cancelled; nothing was added.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="361"/>
        <source>Failed: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/SimulationPanel.cpp" line="393"/>
        <source>Done in %1 ms.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>rotortwin::workbench::UpdatingPage</name>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="54"/>
        <source>&amp;Run update</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="55"/>
        <source>Apply to model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="72"/>
        <source>Checked parameters are fitted (log-parametrised, so they stay positive)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="74"/>
        <source>another parameter path, e.g. disks/*/mass_kg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="75"/>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="76"/>
        <source>Target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="76"/>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="76"/>
        <source>Weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="80"/>
        <source>One undoable model edit (Ctrl+Z restores the model)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="89"/>
        <source>Parameters:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="98"/>
        <source>Targets (identified modes, measured 1x vectors):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="108"/>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="109"/>
        <source>Correlation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="110"/>
        <source>Residuals</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="199"/>
        <source>%1 — cannot be fitted: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="208"/>
        <source>Not in this model, left out: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="250"/>
        <source>Natural frequency (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="251"/>
        <source>%1 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="257"/>
        <source>Damping ratio of the %1 Hz mode (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="267"/>
        <source>1x vector at %1 (selected log)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="268"/>
        <source>from the log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="285"/>
        <source>No parameter is checked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="298"/>
        <source>The weight of &apos;%1&apos; is not a positive number.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="327"/>
        <source>No target is checked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="335"/>
        <source>The model has no unbalance: 1x vector targets compare the model&apos;s unbalance response with the log (add one, or uncheck them).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="344"/>
        <source>model update</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="347"/>
        <source>Cancelling: the optimiser stops at its next model evaluation; the previous result stays ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="351"/>
        <source>Cancelled: %1 after %2 iteration(s); the previous result stays.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="427"/>
        <source>iteration %1 of at most %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="428"/>
        <source>Running model update: iteration %1 (at most %2), cost %3 (start %4) ...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="445"/>
        <source>%1 µm ∠%2° at %3 rpm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="459"/>
        <source>Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="460"/>
        <source>Initial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="461"/>
        <source>Updated</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="462"/>
        <source>Change [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="463"/>
        <source>Std dev</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="464"/>
        <source>Std dev [%]</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="465"/>
        <source>Identifiable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="480"/>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="480"/>
        <source>NO</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="513"/>
        <source>Residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="513"/>
        <source>Before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="513"/>
        <source>After</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="526"/>
        <source>cost |r|²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="532"/>
        <source>%1 after %2 iterations; cost %3 → %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="533"/>
        <source>Converged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="533"/>
        <source>Not converged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="538"/>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="549"/>
        <source>The model changed after the update ran; run the update again before applying it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="556"/>
        <source>Model updating: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="564"/>
        <source>The updated model is not valid; nothing was changed:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../src/workbench/UpdatingPage.cpp" line="566"/>
        <source>Applied to the model (Edit &gt; Undo restores it).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
