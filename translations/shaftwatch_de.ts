<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/Application.cpp" line="48"/>
        <source>loading %1 did not finish</source>
        <translation>Laden von %1 wurde nicht abgeschlossen</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="52"/>
        <source>the inspection did not finish</source>
        <translation>die Inspektion wurde nicht abgeschlossen</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="54"/>
        <source>a step failed (see the log)</source>
        <translation>ein Schritt ist fehlgeschlagen (siehe Protokoll)</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="56"/>
        <source>there is no change %1</source>
        <translation>es gibt keine Veränderung %1</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="66"/>
        <source>cannot write the screenshot %1</source>
        <translation>Bildschirmfoto %1 kann nicht geschrieben werden</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="101"/>
        <source>ShaftWatch: change detection in mine shafts</source>
        <translation>ShaftWatch: Veränderungserkennung in Bergwerksschächten</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="105"/>
        <source>Open the reference campaign DIR.</source>
        <translation>Referenzmessung im Ordner DIR öffnen.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="108"/>
        <source>Open the current campaign DIR.</source>
        <translation>Folgemessung im Ordner DIR öffnen.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="111"/>
        <source>Show the inspection results in DIR.</source>
        <translation>Inspektionsergebnisse im Ordner DIR anzeigen.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="114"/>
        <source>Write the inspection run by --run into DIR.</source>
        <translation>Ergebnisse der mit --run gestarteten Inspektion in den Ordner DIR schreiben.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="117"/>
        <source>Run the inspection of the two campaigns.</source>
        <translation>Inspektion der beiden Messkampagnen ausführen.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="118"/>
        <source>Select change N.</source>
        <translation>Veränderung N auswählen.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="121"/>
        <source>Show the slice at depth D metres.</source>
        <translation>Schnitt in D Meter Teufe anzeigen.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="125"/>
        <source>When the steps are done, save the window to FILE (PNG) and quit.</source>
        <translation>Nach den Schritten das Fenster als FILE (PNG) speichern und beenden.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="128"/>
        <source>Interface language: en or de.</source>
        <translation>Sprache der Oberfläche: en oder de.</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="132"/>
        <source>Reference campaign</source>
        <translation>Referenzmessung</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="134"/>
        <source>Current campaign</source>
        <translation>Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="150"/>
        <source>--select needs a change number (1, 2, ...), not &quot;%1&quot;</source>
        <translation>--select erwartet die Nummer einer Veränderung (1, 2, ...), nicht „%1“</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="159"/>
        <source>--depth needs metres, not &quot;%1&quot;</source>
        <translation>--depth erwartet eine Teufe in Metern, nicht „%1“</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="164"/>
        <source>--run needs --reference DIR and --current DIR</source>
        <translation>--run erfordert --reference DIR und --current DIR</translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="96"/>
        <source>no translation for the language &quot;%1&quot; (en, de)</source>
        <translation>keine Übersetzung für die Sprache „%1“ (en, de)</translation>
    </message>
</context>
<context>
    <name>sw::ui::AppSettings</name>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="86"/>
        <source>Voxel size %1 is outside %2 .. %3.</source>
        <translation>Die Voxelgröße %1 liegt außerhalb des Bereichs %2 bis %3.</translation>
    </message>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="89"/>
        <source>Truncation %1 is outside %2 (two voxels) .. %3.</source>
        <translation>Die Trunkierung %1 liegt außerhalb des Bereichs %2 (zwei Voxel) bis %3.</translation>
    </message>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="92"/>
        <source>Detection threshold %1 is outside %2 .. %3.</source>
        <translation>Der Schwellenwert %1 liegt außerhalb des Bereichs %2 bis %3.</translation>
    </message>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="95"/>
        <source>Minimum change area %1 m² is outside 0 .. %2 m².</source>
        <translation>Die kleinste Veränderung von %1 m² liegt außerhalb des Bereichs 0 bis %2 m².</translation>
    </message>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="99"/>
        <source>Language &quot;%1&quot; is not available (English or German).</source>
        <translation>Die Sprache „%1“ ist nicht verfügbar (Englisch oder Deutsch).</translation>
    </message>
</context>
<context>
    <name>sw::ui::ChangeBoxes</name>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="27"/>
        <source>gain</source>
        <translation>Zuwachs</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="28"/>
        <source>loss</source>
        <translation>Abtrag</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="34"/>
        <source>confirmed</source>
        <translation>bestätigt</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="36"/>
        <source>rejected</source>
        <translation>verworfen</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="40"/>
        <source>pending</source>
        <translation>offen</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="243"/>
        <source>#%1  %2, %3, %4 m</source>
        <translation>#%1  %2, %3, %4 m</translation>
    </message>
</context>
<context>
    <name>sw::ui::ChangeListModel</name>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="134"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="137"/>
        <source>%1°</source>
        <translation>%1°</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="142"/>
        <source>%1 m²</source>
        <translation>%1 m²</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="144"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="186"/>
        <source>Gain: material added to the shaft&apos;s free space</source>
        <translation>Zuwachs: Material im freien Schachtquerschnitt hinzugekommen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="187"/>
        <source>Loss: material removed from the wall</source>
        <translation>Abtrag: Material von der Schachtwand abgetragen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="189"/>
        <source>Footprint on the wall: %1 m²
Box: %2 × %3 × %4 m
Volume: %5 m³</source>
        <translation>Fläche auf der Schachtwand: %1 m²
Hüllquader: %2 × %3 × %4 m
Volumen: %5 m³</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="196"/>
        <source>Displacement of the wall: %1 mm (95th percentile), %2 mm on average</source>
        <translation>Abweichung der Schachtwand: %1 mm (95. Perzentil), im Mittel %2 mm</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="200"/>
        <location filename="../ui/changes/ChangeListModel.cpp" line="251"/>
        <source>How far the change stands above the detection limit (0 to 1)</source>
        <translation>Wie deutlich die Veränderung über der Nachweisgrenze liegt (0 bis 1)</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="215"/>
        <source>ID</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="217"/>
        <source>Depth</source>
        <translation>Teufe</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="219"/>
        <source>Bearing</source>
        <translation>Azimut</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="221"/>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="223"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="225"/>
        <source>Max. disp.</source>
        <translation>Max. Abw.</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="227"/>
        <source>Score</source>
        <translation>Signifikanz</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="229"/>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="231"/>
        <source>Note</source>
        <translation>Notiz</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="239"/>
        <source>Change number, 1, 2, ... by depth</source>
        <translation>Nummer der Veränderung, 1, 2, ... nach Teufe</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="241"/>
        <source>Depth of the change&apos;s centre below the collar (m)</source>
        <translation>Teufe der Mitte der Veränderung unter Rasenhängebank (m)</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="243"/>
        <source>Bearing of the change about the shaft axis, clockwise from north (°)</source>
        <translation>Azimut der Veränderung um die Schachtachse, im Uhrzeigersinn ab Nord (°)</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="245"/>
        <source>Gain: material added to the shaft&apos;s free space; loss: material removed</source>
        <translation>Zuwachs: Material im freien Schachtquerschnitt hinzugekommen; Abtrag: Material abgetragen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="247"/>
        <source>Footprint on the wall (m²); the box extents are in the cell&apos;s tooltip</source>
        <translation>Fläche auf der Schachtwand (m²); die Maße des Hüllquaders stehen im Tooltip der Zelle</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="249"/>
        <source>Largest displacement of the wall (95th percentile, mm)</source>
        <translation>Größte Abweichung der Schachtwand (95. Perzentil, mm)</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="253"/>
        <source>The inspector&apos;s decision: pending, confirmed or rejected</source>
        <translation>Entscheidung des Prüfers: offen, bestätigt oder verworfen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="255"/>
        <source>The inspector&apos;s note</source>
        <translation>Notiz des Prüfers</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="275"/>
        <source>Gain</source>
        <translation>Zuwachs</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="275"/>
        <source>Loss</source>
        <translation>Abtrag</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="281"/>
        <source>Confirmed</source>
        <translation>Bestätigt</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="283"/>
        <source>Rejected</source>
        <translation>Verworfen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="287"/>
        <source>Pending</source>
        <translation>Offen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="291"/>
        <source>gain</source>
        <comment>within a sentence</comment>
        <translation>Zuwachs</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="292"/>
        <source>loss</source>
        <comment>within a sentence</comment>
        <translation>Abtrag</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="298"/>
        <source>confirmed</source>
        <comment>within a sentence</comment>
        <translation>bestätigt</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="300"/>
        <source>rejected</source>
        <comment>within a sentence</comment>
        <translation>verworfen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="304"/>
        <source>pending</source>
        <comment>within a sentence</comment>
        <translation>offen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="373"/>
        <source>Not reviewed yet</source>
        <translation>Noch nicht geprüft</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="375"/>
        <source>an unnamed inspector</source>
        <translation>einem unbekannten Prüfer</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="378"/>
        <source>%1 UTC</source>
        <translation>%1 UTC</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="382"/>
        <source>Confirmed by %1</source>
        <translation>Bestätigt von %1</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="383"/>
        <source>Confirmed by %1 on %2</source>
        <translation>Bestätigt von %1 am %2</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="385"/>
        <source>Rejected by %1</source>
        <translation>Verworfen von %1</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="385"/>
        <source>Rejected by %1 on %2</source>
        <translation>Verworfen von %1 am %2</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="389"/>
        <source>Pending; last edited by %1</source>
        <translation>Offen; zuletzt bearbeitet von %1</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="390"/>
        <source>Pending; last edited by %1 on %2</source>
        <translation>Offen; zuletzt bearbeitet von %1 am %2</translation>
    </message>
</context>
<context>
    <name>sw::ui::ChangeListPanel</name>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="219"/>
        <source>All kinds</source>
        <translation>Alle Arten</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="220"/>
        <source>Show gains, losses or both</source>
        <translation>Zuwachs, Abtrag oder beides anzeigen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="223"/>
        <source>Any status</source>
        <translation>Jeder Status</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="224"/>
        <source>Show the changes with this decision</source>
        <translation>Nur Veränderungen mit dieser Entscheidung anzeigen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="228"/>
        <source>Score ≥ </source>
        <translation>Signifikanz ≥ </translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="229"/>
        <source>Hide changes that stand less far above the detection limit</source>
        <translation>Veränderungen ausblenden, die weniger deutlich über der Nachweisgrenze liegen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="230"/>
        <source>Search notes</source>
        <translation>Notizen durchsuchen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="231"/>
        <source>Decision</source>
        <translation>Entscheidung</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="232"/>
        <source>Confirm (C)</source>
        <translation>Bestätigen (C)</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="233"/>
        <source>Confirm the selected change as a finding (C)</source>
        <translation>Ausgewählte Veränderung als Befund bestätigen (C)</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="234"/>
        <source>Reject (R)</source>
        <translation>Verwerfen (R)</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="235"/>
        <source>Reject the selected change: not a real change of the wall (R)</source>
        <translation>Ausgewählte Veränderung verwerfen: keine echte Veränderung der Schachtwand (R)</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="236"/>
        <source>&amp;Note:</source>
        <translation>&amp;Notiz:</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="237"/>
        <source>What was seen; Enter saves the note</source>
        <translation>Beobachtung; die Eingabetaste speichert die Notiz</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="238"/>
        <source>Hide this message</source>
        <translation>Diese Meldung ausblenden</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="255"/>
        <source>Cannot open the changes: %1</source>
        <translation>Die Veränderungen können nicht geöffnet werden: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ChangeListPanel.cpp" line="363"/>
        <source>%n change(s)</source>
        <translation>
            <numerusform>%n Veränderung</numerusform>
            <numerusform>%n Veränderungen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ChangeListPanel.cpp" line="364"/>
        <source>%1 of %n shown</source>
        <translation>
            <numerusform>%1 von %n angezeigt</numerusform>
            <numerusform>%1 von %n angezeigt</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="365"/>
        <source>No changes</source>
        <translation>Keine Veränderungen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="366"/>
        <source>%1: %2 confirmed, %3 rejected, %4 pending</source>
        <translation>%1: %2 bestätigt, %3 verworfen, %4 offen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="390"/>
        <source>No changes loaded</source>
        <translation>Keine Veränderungen geladen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="391"/>
        <source>Select a change in the list to review it</source>
        <translation>Zum Prüfen eine Veränderung in der Liste auswählen</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="399"/>
        <source>Change %1: %2 at %3 m, bearing %4°</source>
        <translation>Veränderung %1: %2 in %3 m Teufe, Azimut %4°</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="426"/>
        <source>Confirm change %1</source>
        <translation>Bestätigen von Veränderung %1</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="427"/>
        <source>Reject change %1</source>
        <translation>Verwerfen von Veränderung %1</translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="464"/>
        <source>Edit the note of change %1</source>
        <translation>Bearbeiten der Notiz zu Veränderung %1</translation>
    </message>
</context>
<context>
    <name>sw::ui::DepthRuler</name>
    <message>
        <location filename="../ui/view3d/DepthRuler.cpp" line="65"/>
        <source>Depth</source>
        <translation>Teufe</translation>
    </message>
    <message>
        <location filename="../ui/view3d/DepthRuler.cpp" line="248"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
</context>
<context>
    <name>sw::ui::DevelopedViewWidget</name>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="43"/>
        <source> N</source>
        <translation> N</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="45"/>
        <source> E</source>
        <translation> O</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="47"/>
        <source> S</source>
        <translation> S</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="49"/>
        <source> W</source>
        <translation> W</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="278"/>
        <source>bearing %1%2   depth %3 m</source>
        <translation>Azimut %1%2   Teufe %3 m</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="288"/>
        <source>displacement %1</source>
        <translation>Abweichung %1</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="290"/>
        <source> (gain)</source>
        <translation> (Zuwachs)</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="290"/>
        <source> (loss)</source>
        <translation> (Abtrag)</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="294"/>
        <source>seen by the reference only</source>
        <translation>nur in der Referenzmessung erfasst</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="297"/>
        <source>seen by the current only</source>
        <translation>nur in der Folgemessung erfasst</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="300"/>
        <source>seen by neither campaign</source>
        <translation>in keiner Messkampagne erfasst</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="306"/>
        <source>change %1</source>
        <translation>Veränderung %1</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="323"/>
        <source>No developed view: open two campaigns and run the comparison.</source>
        <translation>Keine Abwicklung: Referenz- und Folgemessung öffnen und die Inspektion starten.</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="430"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="437"/>
        <source>depth</source>
        <translation>Teufe</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="469"/>
        <source>%1%2 cm loss</source>
        <translation>%1%2 cm Abtrag</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="470"/>
        <source>gain +%1 cm</source>
        <translation>Zuwachs +%1 cm</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="486"/>
        <source>one campaign only</source>
        <translation>nur eine Messung</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="488"/>
        <source>neither</source>
        <translation>keine Messung</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="495"/>
        <source>gain (outline)</source>
        <translation>Zuwachs (Umriss)</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="496"/>
        <source>loss (outline)</source>
        <translation>Abtrag (Umriss)</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="523"/>
        <source>Fit &amp;width</source>
        <translation>&amp;Volle Breite</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="524"/>
        <source>All bearings across (double-click the view)</source>
        <translation>Alle Azimute über die ganze Breite (Doppelklick in die Ansicht)</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="525"/>
        <source>Whole &amp;shaft</source>
        <translation>Ganzer &amp;Schacht</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="526"/>
        <source>The whole depth range</source>
        <translation>Den gesamten Teufenbereich zeigen</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="569"/>
        <source>Wall displacement, current against reference</source>
        <translation>Abweichung der Schachtwand, Folgemessung gegen Referenzmessung</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="574"/>
        <source>depth %1 to %2 m  %3  unrolled at radius %4 m  %3  cells %5 %6 %7 cm  %3  %8% compared  %3  %n change(s)</source>
        <translation>
            <numerusform>Teufe %1 bis %2 m  %3  abgewickelt auf Radius %4 m  %3  Zellen %5 %6 %7 cm  %3  %8 % verglichen  %3  %n Veränderung</numerusform>
            <numerusform>Teufe %1 bis %2 m  %3  abgewickelt auf Radius %4 m  %3  Zellen %5 %6 %7 cm  %3  %8 % verglichen  %3  %n Veränderungen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="591"/>
        <source>Developed view of the shaft wall</source>
        <translation>Abwicklung der Schachtwand</translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="648"/>
        <source>Point at the wall for bearing, depth and displacement; click an outline to select its change.</source>
        <translation>Mauszeiger auf der Schachtwand zeigt Azimut, Teufe und Abweichung; ein Klick auf einen Umriss wählt dessen Veränderung aus.</translation>
    </message>
</context>
<context>
    <name>sw::ui::JobErrorDialog</name>
    <message>
        <location filename="../ui/jobs/JobErrorDialog.cpp" line="34"/>
        <source>%1 failed</source>
        <translation>%1 fehlgeschlagen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobErrorDialog.cpp" line="36"/>
        <source>%1 could not be completed.</source>
        <translation>%1 konnte nicht abgeschlossen werden.</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobErrorDialog.cpp" line="40"/>
        <source>No reason was given.</source>
        <translation>Es wurde kein Grund angegeben.</translation>
    </message>
</context>
<context>
    <name>sw::ui::JobProgressWidget</name>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="125"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="126"/>
        <source>Stop the running job. Work that is already saved is kept.</source>
        <translation>Den laufenden Vorgang abbrechen. Bereits Gespeichertes bleibt erhalten.</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="127"/>
        <source>Time since the job started</source>
        <translation>Zeit seit dem Start des Vorgangs</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="136"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="140"/>
        <source>%1: cancelling...</source>
        <translation>%1: wird abgebrochen...</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="144"/>
        <source>%1: %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="147"/>
        <source>%1: done in %2 s</source>
        <translation>%1: fertig in %2 s</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="150"/>
        <source>%1: cancelled</source>
        <translation>%1: abgebrochen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="153"/>
        <source>%1: failed (see the log)</source>
        <translation>%1: fehlgeschlagen (siehe Protokoll)</translation>
    </message>
</context>
<context>
    <name>sw::ui::JobRunner</name>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="162"/>
        <source>%1: cancelled before it started</source>
        <translation>%1: vor dem Start abgebrochen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="229"/>
        <source>%1: started</source>
        <translation>%1: gestartet</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="265"/>
        <source>%1: finished in %2 s</source>
        <translation>%1: abgeschlossen in %2 s</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="269"/>
        <source>%1: cancelled</source>
        <translation>%1: abgebrochen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="273"/>
        <source>unknown error</source>
        <translation>unbekannter Fehler</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="276"/>
        <source>%1: failed: %2</source>
        <translation>%1: fehlgeschlagen: %2</translation>
    </message>
</context>
<context>
    <name>sw::ui::JobStage</name>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="11"/>
        <source>aligning</source>
        <translation>Ausrichtung</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="12"/>
        <source>fitting the shaft axis</source>
        <translation>Bestimmung der Schachtachse</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="13"/>
        <source>cutting slices</source>
        <translation>Erzeugen der Schnitte</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="14"/>
        <source>writing frames</source>
        <translation>Schreiben der Aufnahmen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="15"/>
        <source>reading frames</source>
        <translation>Lesen der Aufnahmen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="16"/>
        <source>extracting mesh</source>
        <translation>Extraktion des Dreiecksnetzes</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="17"/>
        <source>extracting surface points</source>
        <translation>Extraktion der Oberflächenpunkte</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="18"/>
        <source>fusing</source>
        <translation>Fusion</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="19"/>
        <source>reading volume</source>
        <translation>Lesen des Volumens</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="20"/>
        <source>writing volume</source>
        <translation>Schreiben des Volumens</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="21"/>
        <source>simulating frames</source>
        <translation>Simulation der Aufnahmen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="22"/>
        <source>reading cloud</source>
        <translation>Lesen der Punktwolke</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="23"/>
        <source>slicing</source>
        <translation>Aufteilen in Schnitte</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="24"/>
        <source>writing mesh</source>
        <translation>Schreiben des Dreiecksnetzes</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="25"/>
        <source>measuring surface noise</source>
        <translation>Bestimmung des Oberflächenrauschens</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="26"/>
        <source>comparing slices</source>
        <translation>Vergleich der Schnitte</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="27"/>
        <source>measuring changes</source>
        <translation>Vermessung der Veränderungen</translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="28"/>
        <source>developed view: displacement</source>
        <translation>Abwicklung: Abweichung</translation>
    </message>
</context>
<context>
    <name>sw::ui::LogPanel</name>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="147"/>
        <source>Debug: </source>
        <translation>Debug: </translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="152"/>
        <source>Warning: </source>
        <translation>Warnung: </translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="155"/>
        <source>Error: </source>
        <translation>Fehler: </translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="255"/>
        <source>&amp;Show:</source>
        <translation>An&amp;zeigen:</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="256"/>
        <source>Everything (debug)</source>
        <translation>Alles (Debug)</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="257"/>
        <source>Information</source>
        <translation>Informationen</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="258"/>
        <source>Warnings and errors</source>
        <translation>Warnungen und Fehler</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="259"/>
        <source>Errors only</source>
        <translation>Nur Fehler</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="260"/>
        <source>The least important messages to show. Hidden messages are kept.</source>
        <translation>Welche Meldungen mindestens angezeigt werden. Ausgeblendete Meldungen bleiben erhalten.</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="261"/>
        <source>Copy</source>
        <translation>Kopieren</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="262"/>
        <source>Copy the selected lines, or all shown lines, to the clipboard</source>
        <translation>Die ausgewählten oder alle angezeigten Zeilen in die Zwischenablage kopieren</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="263"/>
        <source>Clear</source>
        <translation>Leeren</translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="264"/>
        <source>Remove all messages from the panel</source>
        <translation>Alle Meldungen aus dem Protokoll entfernen</translation>
    </message>
</context>
<context>
    <name>sw::ui::MainWindow</name>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="78"/>
        <source>%1 (%n frame(s))</source>
        <translation>
            <numerusform>%1 (%n Aufnahme)</numerusform>
            <numerusform>%1 (%n Aufnahmen)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="263"/>
        <source>ShaftWatch</source>
        <translation>ShaftWatch</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="264"/>
        <source>Slices</source>
        <translation>Schnitte</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="265"/>
        <source>Developed view</source>
        <translation>Abwicklung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="266"/>
        <source>Changes</source>
        <translation>Veränderungen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="267"/>
        <source>Log</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="268"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="269"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="270"/>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="271"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="272"/>
        <source>&amp;Inspection</source>
        <translation>&amp;Inspektion</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="273"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="274"/>
        <source>Open &amp;reference campaign...</source>
        <translation>&amp;Referenzmessung öffnen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="275"/>
        <source>The earlier campaign: the shaft as it was</source>
        <translation>Die frühere Messkampagne: der Schacht im Ausgangszustand</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="276"/>
        <source>Open &amp;current campaign...</source>
        <translation>&amp;Folgemessung öffnen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="277"/>
        <source>The later campaign, compared with the reference</source>
        <translation>Die spätere Messkampagne, die mit der Referenzmessung verglichen wird</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="278"/>
        <source>Open &amp;inspection results...</source>
        <translation>&amp;Inspektionsergebnisse öffnen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="279"/>
        <source>A folder written by an earlier inspection</source>
        <translation>Ein Ordner mit den Ergebnissen einer früheren Inspektion</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="280"/>
        <source>&amp;Run inspection</source>
        <translation>Inspektion &amp;starten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="281"/>
        <source>Fuse, align and compare the two campaigns (F5)</source>
        <translation>Die beiden Messkampagnen fusionieren, ausrichten und vergleichen (F5)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="282"/>
        <source>&amp;Cancel</source>
        <translation>&amp;Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="283"/>
        <source>&amp;Settings...</source>
        <translation>&amp;Einstellungen...</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="284"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="285"/>
        <source>&amp;Undo decision</source>
        <translation>Entscheidung &amp;rückgängig machen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="286"/>
        <source>&amp;Redo decision</source>
        <translation>Entscheidung &amp;wiederholen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="287"/>
        <source>&amp;Fit all</source>
        <translation>&amp;Gesamtansicht</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="288"/>
        <source>Look &amp;down the shaft</source>
        <translation>Blick von &amp;oben</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="289"/>
        <source>Look at the &amp;selection</source>
        <translation>Zur &amp;Auswahl</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="290"/>
        <source>&amp;About ShaftWatch</source>
        <translation>&amp;Über ShaftWatch</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="305"/>
        <source>Opened the %1 campaign %2</source>
        <translation>%1 geöffnet: %2</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="306"/>
        <source>reference</source>
        <translation>Referenzmessung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="306"/>
        <source>current</source>
        <translation>Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="314"/>
        <source>Opening the campaign</source>
        <translation>Öffnen der Messkampagne</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="321"/>
        <source>Reference campaign</source>
        <translation>Referenzmessung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="321"/>
        <source>Current campaign</source>
        <translation>Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="326"/>
        <source>Inspection results</source>
        <translation>Inspektionsergebnisse</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="344"/>
        <source>Run inspection</source>
        <translation>Inspektion starten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="345"/>
        <source>Open a reference and a current campaign first.</source>
        <translation>Bitte zuerst eine Referenzmessung und eine Folgemessung öffnen.</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="354"/>
        <source>Inspection results go to %1</source>
        <translation>Die Inspektionsergebnisse werden in %1 gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="355"/>
        <source>Running the inspection</source>
        <translation>Inspektion</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="359"/>
        <source>Loading the results</source>
        <translation>Laden der Ergebnisse</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="363"/>
        <source>Loading the inspection</source>
        <translation>Laden der Inspektion</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="404"/>
        <source>Opening the change list</source>
        <translation>Öffnen der Veränderungsliste</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="412"/>
        <source>The developed view needs both volumes of a finished inspection.</source>
        <translation>Die Abwicklung benötigt beide Volumen einer abgeschlossenen Inspektion.</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="504"/>
        <source>About ShaftWatch</source>
        <translation>Über ShaftWatch</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="505"/>
        <source>&lt;h3&gt;ShaftWatch %1&lt;/h3&gt;&lt;p&gt;Change detection in vertical mine shafts: two measurement campaigns are fused into truncated signed distance volumes, the later one is aligned to the earlier one, and the shaft wall is compared slice by slice.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;ShaftWatch %1&lt;/h3&gt;&lt;p&gt;Veränderungserkennung in seigeren Schächten: Zwei Messkampagnen werden zu trunkierten vorzeichenbehafteten Distanzvolumen fusioniert, die spätere wird auf die frühere ausgerichtet, und die Schachtwand wird Schnitt für Schnitt verglichen.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="534"/>
        <source>Quit ShaftWatch</source>
        <translation>ShaftWatch beenden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="535"/>
        <source>%1 is still running. Cancel it and quit? Steps already finished are kept and are not redone next time.</source>
        <translation>%1 läuft noch. Abbrechen und beenden? Bereits abgeschlossene Schritte bleiben erhalten und werden beim nächsten Mal nicht wiederholt.</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="566"/>
        <location filename="../ui/MainWindow.cpp" line="606"/>
        <source>Inspection %1</source>
        <translation>Inspektion %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="568"/>
        <source>%1 and %2</source>
        <translation>%1 und %2</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="609"/>
        <source>Reference: %1</source>
        <translation>Referenzmessung: %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="611"/>
        <source>shaft %1 m to %2 m (%3 m)</source>
        <translation>Schacht %1 bis %2 m (%3 m)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="616"/>
        <source>No reference</source>
        <translation>Keine Referenzmessung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="619"/>
        <source>Current: %1</source>
        <translation>Folgemessung: %1</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="621"/>
        <source>no current</source>
        <translation>keine Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="624"/>
        <source>voxel %1 mm</source>
        <translation>Voxel %1 mm</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="627"/>
        <source>volume %1 m to %2 m</source>
        <translation>Volumen %1 bis %2 m</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="629"/>
        <source>%n change(s)</source>
        <translation>
            <numerusform>%n Veränderung</numerusform>
            <numerusform>%n Veränderungen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="631"/>
        <source>not compared yet</source>
        <translation>noch nicht verglichen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="633"/>
        <source>voxel %1 mm (settings)</source>
        <translation>Voxel %1 mm (Einstellungen)</translation>
    </message>
</context>
<context>
    <name>sw::ui::ReviewStore</name>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="47"/>
        <source>change %1 (%2 at %3 m, %4)</source>
        <translation>Veränderung %1 (%2 in %3 m, %4)</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="54"/>
        <location filename="../ui/changes/ReviewStore.cpp" line="69"/>
        <source>%n more</source>
        <translation>
            <numerusform>%n weitere</numerusform>
            <numerusform>%n weitere</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="63"/>
        <source>not set</source>
        <translation>nicht gesetzt</translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="64"/>
        <source>%1 was %2, now %3</source>
        <translation>%1 war %2, jetzt %3</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="106"/>
        <source>%n decision(s) in review.json were made on a detection with other parameters (%1), so none is shown. The file is kept as %2 when you make the first decision.</source>
        <translation>
            <numerusform>%n Entscheidung in review.json stammt aus einer Erkennung mit anderen Parametern (%1) und wird daher nicht angezeigt. Sobald Sie die erste Entscheidung treffen, wird die Datei als %2 aufbewahrt.</numerusform>
            <numerusform>%n Entscheidungen in review.json stammen aus einer Erkennung mit anderen Parametern (%1), daher wird keine angezeigt. Sobald Sie die erste Entscheidung treffen, wird die Datei als %2 aufbewahrt.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="114"/>
        <source>The earlier decisions cannot be read: %1. The file is kept as %2 when you make the first decision.</source>
        <translation>Die früheren Entscheidungen können nicht gelesen werden: %1. Sobald Sie die erste Entscheidung treffen, wird die Datei als %2 aufbewahrt.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="121"/>
        <source>%n earlier decision(s) match no change of this detection: %1. They stay in review.json.</source>
        <translation>
            <numerusform>%n frühere Entscheidung passt zu keiner Veränderung dieser Erkennung: %1. Sie bleibt in review.json erhalten.</numerusform>
            <numerusform>%n frühere Entscheidungen passen zu keiner Veränderung dieser Erkennung: %1. Sie bleiben in review.json erhalten.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="126"/>
        <source>%n decision(s) restored from review.json.</source>
        <translation>
            <numerusform>%n Entscheidung aus review.json wiederhergestellt.</numerusform>
            <numerusform>%n Entscheidungen aus review.json wiederhergestellt.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="143"/>
        <source>No changes are open, so there are no decisions to save.</source>
        <translation>Es sind keine Veränderungen geöffnet, daher gibt es keine Entscheidungen zu speichern.</translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="147"/>
        <source>Cannot keep the earlier decisions: %1 cannot be copied to %2.</source>
        <translation>Die früheren Entscheidungen können nicht aufbewahrt werden: %1 lässt sich nicht nach %2 kopieren.</translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="156"/>
        <source>Cannot save the decisions to %1: %2</source>
        <translation>Die Entscheidungen können nicht in %1 gespeichert werden: %2</translation>
    </message>
</context>
<context>
    <name>sw::ui::SettingsDialog</name>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="119"/>
        <location filename="../ui/settings/SettingsDialog.cpp" line="206"/>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="190"/>
        <source>= %1 voxels</source>
        <translation>= %1 Voxel</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="193"/>
        <source>a patch of about %1 × %1 cm</source>
        <translation>eine Fläche von etwa %1 × %1 cm</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="194"/>
        <source>every change is reported</source>
        <translation>jede Veränderung wird gemeldet</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="207"/>
        <source>3D model (fusion)</source>
        <translation>3D-Modell (Fusion)</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="208"/>
        <source>Change detection</source>
        <translation>Veränderungserkennung</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="209"/>
        <source>Interface</source>
        <translation>Oberfläche</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="211"/>
        <source>&amp;Voxel size:</source>
        <translation>&amp;Voxelgröße:</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="213"/>
        <source>Edge length of the small cubes the 3D model of the shaft is built from. Smaller voxels show finer detail of the wall; halving the size needs about eight times the memory and four times the time. Default: %1 mm.</source>
        <translation>Kantenlänge der kleinen Würfel, aus denen das 3D-Modell des Schachts aufgebaut wird. Kleinere Voxel zeigen feinere Einzelheiten der Schachtwand; die halbe Größe braucht etwa den achtfachen Speicher und die vierfache Zeit. Standard: %1 mm.</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="220"/>
        <source>&amp;Truncation:</source>
        <translation>&amp;Trunkierung:</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="222"/>
        <source>How far in front of and behind the measured wall one measurement counts. It should be larger than the scanner&apos;s noise and at least two voxels; larger values smooth over thin features such as cables. Default: %1 mm.</source>
        <translation>Abschneidedistanz: wie weit vor und hinter der gemessenen Wand eine Messung zählt. Sie sollte größer als das Rauschen des Scanners sein und mindestens zwei Voxel betragen; größere Werte glätten dünne Objekte wie Kabel weg. Standard: %1 mm.</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="230"/>
        <source>Use the &amp;measured detection limit (LoD95, recommended)</source>
        <translation>&amp;Gemessene Nachweisgrenze verwenden (LoD95, empfohlen)</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="232"/>
        <source>Report a change only where the two surveys differ by more than their level of detection. It is measured from the surface noise of both surveys and the alignment error, with 95 % confidence.</source>
        <translation>Eine Veränderung nur dort melden, wo sich die beiden Messungen um mehr als ihre Nachweisgrenze unterscheiden. Sie wird aus dem Oberflächenrauschen beider Messungen und dem Ausrichtungsfehler bestimmt, mit 95 % Konfidenz.</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="235"/>
        <source>&amp;Fixed threshold:</source>
        <translation>&amp;Fester Schwellenwert:</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="237"/>
        <source>Report a change wherever the wall moved by more than this distance, whatever the measured noise. Use it to match a fixed tolerance; set below the noise, it reports noise as changes.</source>
        <translation>Eine Veränderung überall dort melden, wo die Schachtwand um mehr als diesen Abstand abweicht, unabhängig vom gemessenen Rauschen. Geeignet für eine feste Toleranz; unterhalb des Rauschens gewählt, wird Rauschen als Veränderung gemeldet.</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="243"/>
        <source>Smallest &amp;change:</source>
        <translation>&amp;Kleinste Veränderung:</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="244"/>
        <source>Changes covering less wall than this are dropped as noise (loose stones, cables, splinters). Default: %1 m².</source>
        <translation>Veränderungen, die weniger Wandfläche bedecken, werden als Rauschen übergangen (lose Steine, Kabel, Splitter). Standard: %1 m².</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="250"/>
        <source>Changes to the 3D model and the detection apply the next time the inspection runs.</source>
        <translation>Änderungen an 3D-Modell und Veränderungserkennung gelten ab dem nächsten Start der Inspektion.</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="253"/>
        <source>&amp;Language:</source>
        <translation>&amp;Sprache:</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="254"/>
        <source>System default</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="255"/>
        <source>The language of menus and dialogs.</source>
        <translation>Die Sprache der Menüs und Dialoge.</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="256"/>
        <source>The new language is used as soon as you press OK.</source>
        <translation>Die neue Sprache gilt, sobald Sie auf OK klicken.</translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="271"/>
        <source>Set the voxel size, truncation, detection limit and smallest change back to the defaults. The language stays.</source>
        <translation>Voxelgröße, Trunkierung, Nachweisgrenze und kleinste Veränderung auf die Standardwerte zurücksetzen. Die Sprache bleibt erhalten.</translation>
    </message>
</context>
<context>
    <name>sw::ui::ShaftView</name>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="136"/>
        <source>Surface:</source>
        <translation>Oberfläche:</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="138"/>
        <source>Reference</source>
        <translation>Referenzmessung</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="139"/>
        <source>Current</source>
        <translation>Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="140"/>
        <source>Displacement</source>
        <translation>Abweichung</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="141"/>
        <source>Which surface the 3D view shows</source>
        <translation>Welche Oberfläche die 3D-Ansicht zeigt</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="147"/>
        <source>Fit all</source>
        <translation>Gesamtansicht</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="148"/>
        <source>Show the whole shaft (R)</source>
        <translation>Den ganzen Schacht zeigen (R)</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="149"/>
        <source>Look down the shaft</source>
        <translation>Blick von oben</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="150"/>
        <source>View from above the collar along the shaft axis</source>
        <translation>Blick von oberhalb der Rasenhängebank entlang der Schachtachse</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="152"/>
        <source>Look at selection</source>
        <translation>Zur Auswahl</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="153"/>
        <source>Frame the selected change from inside the shaft</source>
        <translation>Die ausgewählte Veränderung von innen im Schacht ins Bild nehmen</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="238"/>
        <source>Displacement (mm)</source>
        <translation>Abweichung (mm)</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="275"/>
        <location filename="../ui/view3d/ShaftView.cpp" line="521"/>
        <source>No surface loaded</source>
        <translation>Keine Oberfläche geladen</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="390"/>
        <source>Cannot show the %1 surface: %2</source>
        <translation>Die Oberfläche der %1 kann nicht angezeigt werden: %2</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="391"/>
        <source>current</source>
        <translation>Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="391"/>
        <source>reference</source>
        <translation>Referenzmessung</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="480"/>
        <source>gain</source>
        <translation>Zuwachs</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="481"/>
        <source>loss</source>
        <translation>Abtrag</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="519"/>
        <source>Preparing the 3D surface...</source>
        <translation>3D-Oberfläche wird vorbereitet...</translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="711"/>
        <source>Slice %1 m</source>
        <translation>Schnitt %1 m</translation>
    </message>
</context>
<context>
    <name>sw::ui::SliceViewer</name>
    <message>
        <location filename="../ui/slice/SliceFrame.cpp" line="113"/>
        <source>Cannot extract the slice at z = %1 m: %2</source>
        <translation>Der Schnitt bei z = %1 m kann nicht erzeugt werden: %2</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="198"/>
        <source>Reference</source>
        <translation>Referenzmessung</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="200"/>
        <source>Current</source>
        <translation>Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="202"/>
        <source>Difference (current %1 reference)</source>
        <translation>Differenz (Folge %1 Referenz)</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="216"/>
        <source>No reference volume</source>
        <translation>Kein Volumen der Referenzmessung</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="217"/>
        <source>No current volume</source>
        <translation>Kein Volumen der Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="219"/>
        <source>Needs a reference and a current volume</source>
        <translation>Benötigt die Volumen von Referenz- und Folgemessung</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="221"/>
        <source>Voxel sizes differ (%1 cm and %2 cm): no difference</source>
        <translation>Unterschiedliche Voxelgrößen (%1 cm und %2 cm): keine Differenz</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="225"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="322"/>
        <source>Loading…</source>
        <translation>Wird geladen…</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="227"/>
        <source>No data at this depth</source>
        <translation>Keine Daten in dieser Teufe</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="426"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="427"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="758"/>
        <source>%1 cm</source>
        <translation>%1 cm</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="430"/>
        <source>Scale</source>
        <translation>Maßstab</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="449"/>
        <source>N</source>
        <translation>N</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="453"/>
        <source>north up, east right</source>
        <translation>Nord oben, Ost rechts</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="466"/>
        <source>Signed distance to the wall</source>
        <translation>Abstand zur Wand (±)</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="467"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="819"/>
        <source>unobserved</source>
        <translation>nicht erfasst</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="468"/>
        <source>%1%2 mm rock</source>
        <translation>%1%2 mm Gebirge</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="469"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="485"/>
        <source>%1%2 mm</source>
        <translation>%1%2 mm</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="470"/>
        <source>wall</source>
        <translation>Wand</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="471"/>
        <source>free +%1 mm</source>
        <translation>frei +%1 mm</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="472"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="488"/>
        <source>+%1 mm</source>
        <translation>+%1 mm</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="482"/>
        <source>Current %1 reference, where both saw the voxel</source>
        <translation>Folge %1 Referenz (von beiden erfasst)</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="483"/>
        <source>not in both</source>
        <translation>nicht in beiden</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="484"/>
        <source>%1%2 mm gain</source>
        <translation>%1%2 mm Zuwachs</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="487"/>
        <source>loss +%1 mm</source>
        <translation>Abtrag +%1 mm</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="525"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="528"/>
        <source>Depth below the collar</source>
        <translation>Teufe unter Rasenhängebank</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="529"/>
        <source>&amp;Depth:</source>
        <translation>&amp;Teufe:</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="536"/>
        <source>&amp;Fit</source>
        <translation>&amp;Einpassen</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="538"/>
        <source>Show the whole shaft cross-section (double-click a pane)</source>
        <translation>Den ganzen Schachtquerschnitt zeigen (Doppelklick in ein Bild)</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="547"/>
        <source>Depth</source>
        <translation>Teufe</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="757"/>
        <source>Depth %1 m</source>
        <translation>Teufe %1 m</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="757"/>
        <source>No volume</source>
        <translation>Kein Volumen</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="759"/>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="760"/>
        <source>Wheel, %1%2: 1 layer (%3)  ·  PgUp/PgDn: %4 layers (%5 m)  ·  Ctrl+wheel: zoom  ·  drag: pan</source>
        <translation>Mausrad, %1%2: 1 Schicht (%3)  ·  Bild↑/Bild↓: %4 Schichten (%5 m)  ·  Strg+Mausrad: Zoom  ·  Ziehen: Verschieben</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="767"/>
        <source>Depth %1 to %2 m</source>
        <translation>Teufe %1 bis %2 m</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="805"/>
        <source>Point at a pane for the values under the cursor.</source>
        <translation>Mauszeiger auf ein Bild zeigt die Werte an dieser Stelle.</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="813"/>
        <source>x %1 m, y %2 m</source>
        <translation>x %1 m, y %2 m</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="816"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="822"/>
        <source> (truncated)</source>
        <translation> (trunkiert)</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="826"/>
        <source>reference %1</source>
        <translation>Referenzmessung %1</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="830"/>
        <source>current %1</source>
        <translation>Folgemessung %1</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="835"/>
        <source>not seen by both</source>
        <translation>nicht in beiden erfasst</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="837"/>
        <source> (gain)</source>
        <translation> (Zuwachs)</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="837"/>
        <source> (loss)</source>
        <translation> (Abtrag)</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="838"/>
        <source>difference %1</source>
        <translation>Differenz %1</translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="840"/>
        <source>change %1</source>
        <translation>Veränderung %1</translation>
    </message>
</context>
<context>
    <name>sw::ui::Translation</name>
    <message>
        <location filename="../ui/settings/Translation.cpp" line="75"/>
        <source>No Qt translation for %1 in %2: standard dialogs stay English (install the package qt6-translations-l10n).</source>
        <translation>Keine Qt-Übersetzung für %1 in %2: Standarddialoge bleiben englisch (Paket qt6-translations-l10n installieren).</translation>
    </message>
</context>
</TS>
