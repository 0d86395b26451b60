#!/usr/bin/env python3
"""Fill translations/rotortwin_nb.ts (Norwegian bokmål) and the plural forms of rotortwin_en.ts
after `cmake --build BUILD --target rotortwin_workbench_lupdate` has collected the source strings.
Strings not in the tables below stay "unfinished" (shown in English) for a translator in Linguist."""
import sys
import xml.etree.ElementTree as ET

NB = {
"&File": "&Fil", "&Edit": "R&ediger", "&View": "&Vis", "&Analysis": "&Analyse", "&Help": "&Hjelp",
"Open &recent": "Åpne &nylige",
"Time traces": "Tidsforløp", "Orbits": "Baner", "Spectrum": "Spektrum", "Bode": "Bode", "Polar": "Polar",
"Campbell": "Campbell", "Waterfall": "Fossefall", "Mode shapes": "Modeformer", "3D shaft": "3D-aksling",
"Import": "Import", "Modal identification": "Modal identifikasjon", "Model": "Modell",
"Simulation": "Simulering", "Compare": "Sammenlign", "History": "Historikk",
"&Open model...": "Åpne &modell...", "&Open project or model...": "&Åpne prosjekt eller modell...",
"&Import log...": "&Importer logg...", "&Save project": "&Lagre prosjekt",
"Save project &as...": "Lagre prosjekt &som...", "Export &report (HTML/PDF)...": "Eksporter &rapport (HTML/PDF)...",
"&Export current view (PNG/SVG/CSV)...": "&Eksporter gjeldende visning (PNG/SVG/CSV)...",
"&Quit": "&Avslutt", "&Settings...": "&Innstillinger...", "&Run analysis": "&Kjør analyse",
"&Cancel analysis": "&Avbryt analyse", "&About RotorTwin": "&Om RotorTwin", "About RotorTwin": "Om RotorTwin",
"Show %1": "Vis %1",
"Units: displacement %1 pk, speed rpm, frequency Hz, stiffness N/m, damping N s/m": "Enheter: forskyvning %1 pk, turtall o/min, frekvens Hz, stivhet N/m, demping N s/m",
"untitled": "uten navn",
"Model: %1, L = %2 m, %3 disks, %4 bearings, %5 probes": "Modell: %1, L = %2 m, %3 skiver, %4 lagre, %5 prober",
"Cannot open model": "Kan ikke åpne modellen", "Cannot open project": "Kan ikke åpne prosjektet",
"Cannot save project": "Kan ikke lagre prosjektet", "Cannot import log": "Kan ikke importere loggen",
"Saved %1": "Lagret %1", "Logs not found: %1": "Fant ikke logger: %1",
"Recover unsaved work?": "Gjenopprette ulagret arbeid?",
"RotorTwin did not close normally. Recover the project as it was at the last autosave (%1)?": "RotorTwin ble ikke avsluttet normalt. Gjenopprette prosjektet slik det var ved siste autolagring (%1)?",
"Recovered the autosaved project": "Gjenopprettet det autolagrede prosjektet", "Recovery failed": "Gjenoppretting mislyktes",
"Model: %1": "Modell: %1", "Model response %1 ms": "Modellrespons %1 ms", "Signal": "Signal",
" (simulated)": " (simulert)", "%1 model (live)": "%1 modell (direkte)", "%1 measured": "%1 målt",
"model z = %1 m": "modell z = %1 m", "Operating deflection at %1 rpm": "Driftsutbøyning ved %1 o/min",
"1x unbalance response": "1x ubalanserespons", "1x operating deflection at %1 rpm": "1x driftsutbøyning ved %1 o/min",
"1x peak %1 rpm": "1x topp %1 o/min", "Unsaved changes": "Ulagrede endringer",
"The project has unsaved changes. Save them?": "Prosjektet har ulagrede endringer. Lagre dem?",
"Open a rotor model": "Åpne en rotormodell", "Rotor models (*.rotor.json)": "Rotormodeller (*.rotor.json)",
"Open": "Åpne", "Projects and models (*.rotortwin.json *.rotor.json);;All files (*)": "Prosjekter og modeller (*.rotortwin.json *.rotor.json);;Alle filer (*)",
"Save project": "Lagre prosjekt", "RotorTwin projects (*.rotortwin.json)": "RotorTwin-prosjekter (*.rotortwin.json)",
"Export report": "Eksporter rapport", "Report": "Rapport", "Report written to %1": "Rapport skrevet til %1",
"Export 3D view": "Eksporter 3D-visning", "PNG image (*.png)": "PNG-bilde (*.png)", "Export view": "Eksporter visning",
"PNG image (*.png);;SVG image (*.svg);;CSV data (*.csv)": "PNG-bilde (*.png);;SVG-bilde (*.svg);;CSV-data (*.csv)",
"Export": "Eksport", "<model as opened>": "<modellen som åpnet>",
"Settings": "Innstillinger", "&Language:": "&Språk:", "&Displacement unit:": "&Forskyvningsenhet:",
"&Autosave every:": "&Autolagre hvert:", " s": " s",
"A new language applies to menus at once and to every panel after a restart.": "Et nytt språk gjelder menyene straks og alle paneler etter omstart.",
"System default": "Systemets standard",
"&Import": "&Importer", "Browse...": "Bla gjennom...",
"Choose or drop a log file (.csv .mat .lvm .uff .wav)": "Velg eller slipp en loggfil (.csv .mat .lvm .uff .wav)",
" Hz": " Hz", "from file": "fra filen", "Sample rate for files that do not state one": "Samplingsfrekvens for filer som ikke oppgir den",
"File:": "Fil:", "Sample rate:": "Samplingsfrekvens:", "Channel": "Kanal", "File unit": "Enhet i filen",
"Rate [Hz]": "Frekvens [Hz]", "Samples": "Sampler", "Role": "Rolle", "Probe": "Probe", "Unit": "Enhet", "Scale": "Skala",
"Choose a log": "Velg en logg",
"Rig logs (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;All files (*)": "Rigglogger (*.csv *.tsv *.txt *.dat *.mat *.lvm *.uff *.unv *.wav *.flac);;Alle filer (*)",
"unused": "ubrukt", "probe": "probe", "keyphasor": "keyphasor", "Choose a file first.": "Velg en fil først.",
"Shaft": "Aksling", "Disks": "Skiver", "Bearings": "Lagre", "Probes": "Prober", "Unbalances": "Ubalanser",
"Add": "Legg til", "Remove": "Fjern", "Length [m]": "Lengde [m]", "Outer Ø start [m]": "Ytre Ø start [m]",
"Outer Ø end [m]": "Ytre Ø slutt [m]", "Inner Ø start [m]": "Indre Ø start [m]", "Inner Ø end [m]": "Indre Ø slutt [m]",
"Material": "Materiale", "Name": "Navn", "Position [m]": "Posisjon [m]", "Mass [kg]": "Masse [kg]",
"Ip [kg m²]": "Ip [kg m²]", "Id [kg m²]": "Id [kg m²]", "Angle [°]": "Vinkel [°]", "m e [kg m]": "m e [kg m]", "Phase [°]": "Fase [°]",
"%1: \"%2\" is not a number": "%1: «%2» er ikke et tall", "Set %1 of %2 %3": "Sett %1 i %2 %3",
"Rejected: ": "Avvist: ", "Add to %1": "Legg til i %1", "Remove from %1": "Fjern fra %1",
"No bearing to tune": "Ingen lagre å justere", "Live tuning: bearing \"%1\"%2": "Direkte justering: lager «%1»%2",
" (tabulated: the whole table scales)": " (tabulert: hele tabellen skaleres)", "Tune %1 of %2": "Juster %1 i %2",
"Click a section, disk, bearing, probe or unbalance to edit it": "Klikk på en seksjon, skive, lager, probe eller ubalanse for å redigere den",
"No shaft sections": "Ingen akslingsseksjoner", "%1 nodes, L = %2 m": "%1 noder, L = %2 m",
"&Run": "&Kjør", "Cancel": "Avbryt", " rpm": " o/min",
"Double-click to rename; checked runs are drawn in the views": "Dobbeltklikk for å gi nytt navn; avkryssede kjøringer tegnes i visningene",
"Remove run": "Fjern kjøring", "Analysis:": "Analyse:", "Speed from:": "Turtall fra:", "Speed to:": "Turtall til:",
"Speed steps:": "Turtallssteg:", "Operating speed:": "Driftsturtall:", "Modes:": "Moder:", "Runs:": "Kjøringer:",
"Speed to must be above speed from.": "Turtall til må være over turtall fra.", "Running %1 ...": "Kjører %1 ...",
"Cancelling ...": "Avbryter ...", "Cancelled; nothing was added.": "Avbrutt; ingenting ble lagt til.",
"Failed: %1": "Mislyktes: %1", "Done in %1 ms.": "Ferdig på %1 ms.",
"Unbalance response sweep": "Ubalanserespons over turtall",
"Probe": "Probe", "Measured 1x [%1 pk]": "Målt 1x [%1 pk]", "Model 1x [%1 pk]": "Modell 1x [%1 pk]",
"Error [%]": "Feil [%]", "χ = X_true/X_model": "χ = X_sann/X_modell", "Measured lag [°]": "Målt faseforsinkelse [°]",
"Model lag [°]": "Modellens faseforsinkelse [°]", "Δ phase [°]": "Δ fase [°]",
"Import a log with a keyphasor and probe channels to compare.": "Importer en logg med keyphasor og probekanaler for å sammenligne.",
"%1 at %2 rpm (%3 revolutions) against the model at the same speed": "%1 ved %2 o/min (%3 omdreininger) mot modellen ved samme turtall",
"Residual: model - measured, 1x amplitude [%]": "Residual: modell - målt, 1x amplitude [%]", "error %": "feil %",
"%1: unit \"%2\" is not a length; map it with a scale to mm or m": "%1: enheten «%2» er ikke en lengde; koble den med en skala til mm eller m",
"&Identify": "&Identifiser", "&Accept into model": "&Godta i modellen", " kg": " kg",
"Mass for k = (2π fn)² m and c = 2 m ζ (2π fn); an equivalent value": "Masse for k = (2π fn)² m og c = 2 m ζ (2π fn); en ekvivalent verdi",
"Method": "Metode", "fn [Hz]": "fn [Hz]", "ζ": "ζ", "k [N/m]": "k [N/m]", "c [N s/m]": "c [N s/m]",
"Hammer test log:": "Hammertest-logg:", "Channel:": "Kanal:", "Band:": "Bånd:", "Mass:": "Masse:", "Into bearing:": "Inn i lager:",
"(project only)": "(bare prosjektet)", "Import a hammer-test log first.": "Importer en hammertest-logg først.",
"Decay": "Utsvingning", "peak + half power": "topp + halv effekt", "log decrement": "logaritmisk dekrement",
"Stabilisation diagram (LSCF)": "Stabiliseringsdiagram (LSCF)", "stable": "stabil", "not stable": "ikke stabil",
"Frequency [Hz]": "Frekvens [Hz]", "Model order": "Modellorden", "LSCF stable pole": "stabil LSCF-pol",
"Identification failed: %1": "Identifikasjon mislyktes: %1", "No peak found in the band.": "Ingen topp funnet i båndet.",
"Select a result to accept.": "Velg et resultat å godta.", "Rejected: %1": "Avvist: %1",
"Identified %1 = %2 N/m into %3": "Identifisert %1 = %2 N/m inn i %3",
"Accepted fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.": "Godtok fn = %1 Hz, ζ = %2, k = %3 N/m for m = %4 kg.",
"Channel %1: the scale must be a finite, non-zero number": "Kanal %1: skalaen må være et endelig tall forskjellig fra null",
"Channel %1: the model has no probe named \"%2\"": "Kanal %1: modellen har ingen probe som heter «%2»",
"Channel %1: probe %2 is already mapped to another channel": "Kanal %1: probe %2 er allerede koblet til en annen kanal",
"Only one channel can be the keyphasor (%1 are)": "Bare én kanal kan være keyphasor (%1 er det)",
"%1: the PDF could not be written": "%1: PDF-filen kunne ikke skrives", "%1: cannot write: %2": "%1: kan ikke skrive: %2",
"Export a chart": "Eksporter et diagram",
"<b>RotorTwin</b> %1<br>Digital-twin workbench for rotor test rigs (Bently Nevada RK 4).<br>GPL-3.0-or-later.": "<b>RotorTwin</b> %1<br>Digital tvilling-arbeidsbenk for rotorrigger (Bently Nevada RK 4).<br>GPL-3.0-or-later.",
"normalised": "normalisert", "Modes at %1 rpm": "Moder ved %1 o/min", "mode %1: %2 Hz %3": "mode %1: %2 Hz %3",
"PDF (*.pdf);;HTML (*.html)": "PDF (*.pdf);;HTML (*.html)",
# Time response with speed control, measured orbits and run-up maps.
"Time response with speed control": "Tidsrespons med turtallsregulering",
"Modes at the operating speed": "Moder ved driftsturtall", "Campbell diagram": "Campbell-diagram",
"Critical speeds": "Kritiske turtall",
"The model has no drive (/drive: motor inertia and coupling): a time response with speed control needs one. Add it in the model file.": "Modellen har ingen drivlinje (/drive: motortreghet og kobling): en tidsrespons med turtallsregulering trenger en. Legg den til i modellfilen.",
"Kp must be zero or positive (it is %1 N m s/rad).": "Kp må være null eller positiv (den er %1 N m s/rad).",
"Ki must be zero or positive (it is %1 N m/rad).": "Ki må være null eller positiv (den er %1 N m/rad).",
"Duration must be above 0 s (it is %1 s).": "Varighet må være over 0 s (den er %1 s).",
"Sample rate must be above 0 Hz (it is %1 Hz).": "Samplingsrate må være over 0 Hz (den er %1 Hz).",
"Duration times sample rate gives %1 samples; at most 2000000 are kept.": "Varighet ganger samplingsrate gir %1 sampler; høyst 2000000 beholdes.",
"Ramp time must be above 0 s (it is %1 s).": "Rampetid må være over 0 s (den er %1 s).",
"Ramp from and Ramp to must be zero or positive speeds.": "Rampe fra og Rampe til må være null eller positive turtall.",
"Reference speed must be zero or positive.": "Referanseturtall må være null eller positivt.",
"Constant speed": "Konstant turtall", "Ramp": "Rampe", " s": " s", " N m s/rad": " N m s/rad",
" N m/rad": " N m/rad", " Hz": " Hz",
"Proportional gain of the motor speed controller; Kp = Ki = 0 designs both from the drive inertia for a 2 Hz closed loop": "Proporsjonal forsterkning i motorens turtallsregulator; Kp = Ki = 0 dimensjonerer begge fra drivlinjens treghet for en lukket sløyfe på 2 Hz",
"Reference:": "Referanse:", "Reference speed:": "Referanseturtall:", "Ramp from:": "Rampe fra:",
"Ramp to:": "Rampe til:", "Ramp time:": "Rampetid:", "Kp:": "Kp:", "Ki:": "Ki:",
"Duration:": "Varighet:", "Sample rate:": "Samplingsrate:",
"shaft speed": "akselturtall", "reference speed": "referanseturtall",
"%1 measured%2": "%1 målt%2", "%1/%2 measured%3": "%1/%2 målt%3",
"%1/%2 model 1x (live)": "%1/%2 modell 1x (direkte)",
"mode %1 %2 (live)": "mode %1 %2 (direkte)",
"Stabilisation diagram: needs complex data (a decay or an FRF); this spectrum is magnitude only": "Stabiliseringsdiagram: trenger komplekse data (en utsvingning eller en FRF); dette spekteret har bare amplitude",
}
PLURAL = {
"%n channel(s)": ("%n kanal", "%n kanaler"),
"%n spectrum/spectra (frequency data)": ("%n spektrum (frekvensdata)", "%n spektre (frekvensdata)"),
"%n result(s); select one and accept it.": ("%n resultat; velg det og godta det.", "%n resultater; velg ett og godta det."),
}
PLURAL_EN = {
"%n channel(s)": ("%n channel", "%n channels"),
"%n spectrum/spectra (frequency data)": ("%n spectrum (frequency data)", "%n spectra (frequency data)"),
"%n result(s); select one and accept it.": ("%n result; select it and accept it.", "%n results; select one and accept it."),
}


def fill(path, table, plurals, language):
    tree = ET.parse(path)
    root = tree.getroot()
    root.set("language", language)
    done = missing = 0
    for message in root.iter("message"):
        source = message.findtext("source")
        translation = message.find("translation")
        if translation is None:
            translation = ET.SubElement(message, "translation")
        if message.get("numerus") == "yes":
            forms = plurals.get(source)
            if not forms:
                missing += 1
                continue
            for child in list(translation):
                translation.remove(child)
            translation.text = None
            for form in forms:
                ET.SubElement(translation, "numerusform").text = form
        elif source in table:
            translation.text = table[source]
        else:
            missing += 1
            continue
        translation.attrib.pop("type", None)
        done += 1
    tree.write(path, encoding="utf-8", xml_declaration=True)
    print(f"{path}: {done} translated, {missing} left unfinished")


if __name__ == "__main__":
    here = sys.argv[1] if len(sys.argv) > 1 else "."
    fill(f"{here}/rotortwin_nb.ts", NB, PLURAL, "nb_NO")
    fill(f"{here}/rotortwin_en.ts", {}, PLURAL_EN, "en")
