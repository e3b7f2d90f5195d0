<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_GB">
<context>
    <name>ProjectStore</name>
    <message>
        <location filename="../ui/project/ProjectStore.cpp" line="78"/>
        <source>Could not save %1: the project is not valid (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectStore.cpp" line="88"/>
        <location filename="../ui/project/ProjectStore.cpp" line="93"/>
        <location filename="../ui/project/ProjectStore.cpp" line="105"/>
        <source>Could not save %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectStore.cpp" line="99"/>
        <source>Could not save %1: the data did not reach the disk (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectStore.cpp" line="116"/>
        <location filename="../ui/project/ProjectStore.cpp" line="121"/>
        <source>Could not open %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectStore.cpp" line="147"/>
        <source>Could not create the autosave folder %1.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/Application.cpp" line="51"/>
        <source>cannot open the project %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="52"/>
        <location filename="../ui/Application.cpp" line="56"/>
        <source>loading %1 did not finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="60"/>
        <source>the inspection did not finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="62"/>
        <source>a step failed (see the log)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="64"/>
        <source>there is no change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="74"/>
        <source>cannot write the screenshot %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="115"/>
        <source>ShaftWatch: change detection in mine shafts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="119"/>
        <source>Open the project FILE (.swproj).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="122"/>
        <source>Open the reference campaign DIR.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="125"/>
        <source>Open the current campaign DIR.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="128"/>
        <source>Show the inspection results in DIR.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="131"/>
        <source>Write the inspection run by --run into DIR.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="134"/>
        <source>Run the inspection of the two campaigns.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="135"/>
        <source>Select change N.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="138"/>
        <source>Show the slice at depth D metres.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="142"/>
        <source>When the steps are done, save the window to FILE (PNG) and quit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="145"/>
        <source>Interface language: en or de.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="150"/>
        <source>Reference campaign, or a project file (.swproj)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="152"/>
        <source>Current campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="173"/>
        <source>--select needs a change number (1, 2, ...), not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="182"/>
        <source>--depth needs metres, not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="187"/>
        <source>--run needs --reference DIR and --current DIR</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="110"/>
        <source>no translation for the language &quot;%1&quot; (en, de)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::AppSettings</name>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="86"/>
        <source>Voxel size %1 is outside %2 .. %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="89"/>
        <source>Truncation %1 is outside %2 (two voxels) .. %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="92"/>
        <source>Detection threshold %1 is outside %2 .. %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="95"/>
        <source>Minimum change area %1 m² is outside 0 .. %2 m².</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/AppSettings.cpp" line="99"/>
        <source>Language &quot;%1&quot; is not available (English or German).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ChangeBoxes</name>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="27"/>
        <source>gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="28"/>
        <source>loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="34"/>
        <source>confirmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="36"/>
        <source>rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="40"/>
        <source>pending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="246"/>
        <source>D%1  %2, dismissed, %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="251"/>
        <source>#%1  %2, %3, %4 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ChangeListModel</name>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="165"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="168"/>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="173"/>
        <source>%1 m²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="175"/>
        <location filename="../ui/changes/ChangeListModel.cpp" line="177"/>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="236"/>
        <source>Gain: material added to the shaft&apos;s free space</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="237"/>
        <source>Loss: material removed from the wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="239"/>
        <source>Footprint on the wall: %1 m²
Box: %2 × %3 × %4 m
Volume: %5 m³</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="244"/>
        <source>Displacement of the wall: %1 mm (95th percentile), %2 mm on average</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="248"/>
        <location filename="../ui/changes/ChangeListModel.cpp" line="253"/>
        <source>Stands out of the campaigns&apos; own points by %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="255"/>
        <source>Not checked against the campaigns&apos; points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="257"/>
        <location filename="../ui/changes/ChangeListModel.cpp" line="328"/>
        <source>How far the change stands above the detection limit (0 to 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="261"/>
        <source>Not assessed yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="265"/>
        <source>No deadline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="266"/>
        <source>Overdue: the deadline %1 has passed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="267"/>
        <source>To be done by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="280"/>
        <source>ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="282"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="284"/>
        <source>Bearing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="286"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="288"/>
        <source>Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="290"/>
        <source>Max. disp.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="292"/>
        <source>In points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="294"/>
        <source>Score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="296"/>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="298"/>
        <source>Severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="300"/>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="302"/>
        <source>Deadline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="304"/>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="312"/>
        <source>Change number, 1, 2, ... by depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="314"/>
        <source>Depth of the change&apos;s centre below the collar (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="316"/>
        <source>Bearing of the change about the shaft axis, clockwise from north (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="318"/>
        <source>Gain: material added to the shaft&apos;s free space; loss: material removed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="320"/>
        <source>Footprint on the wall (m²); the box extents are in the cell&apos;s tooltip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="322"/>
        <source>Largest displacement of the wall (95th percentile, mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="324"/>
        <source>How far the change stands out of the campaigns&apos; own points (mm); one that stands out by less than the detection limit is dismissed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="330"/>
        <source>The inspector&apos;s decision: pending, confirmed or rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="332"/>
        <source>How urgent the finding is: low, medium, high or critical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="334"/>
        <source>What is to be done about it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="336"/>
        <source>By when it is to be done (year-month-day); overdue ones in bold red</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="338"/>
        <source>The inspector&apos;s note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="355"/>
        <source>Gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="355"/>
        <source>Loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="361"/>
        <source>Confirmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="363"/>
        <source>Rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="367"/>
        <source>Pending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="373"/>
        <source>Low</source>
        <comment>severity</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="375"/>
        <source>Medium</source>
        <comment>severity</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="377"/>
        <source>High</source>
        <comment>severity</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="379"/>
        <source>Critical</source>
        <comment>severity</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="383"/>
        <source>Not assessed</source>
        <comment>severity</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="403"/>
        <source>gain</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="404"/>
        <source>loss</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="410"/>
        <source>confirmed</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="412"/>
        <source>rejected</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="416"/>
        <source>pending</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="506"/>
        <source>Not reviewed yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="508"/>
        <source>an unnamed inspector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="511"/>
        <source>%1 UTC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="515"/>
        <source>Confirmed by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="516"/>
        <source>Confirmed by %1 on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="518"/>
        <source>Rejected by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="518"/>
        <source>Rejected by %1 on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="522"/>
        <source>Pending; last edited by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="523"/>
        <source>Pending; last edited by %1 on %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ChangeListPanel</name>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="355"/>
        <source>All kinds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="356"/>
        <source>Show gains, losses or both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="359"/>
        <source>Any status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="360"/>
        <source>Show the changes with this decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="364"/>
        <source>Any severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="365"/>
        <source>Show the changes of this severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="371"/>
        <source>Score ≥ </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="372"/>
        <source>Hide changes that stand less far above the detection limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="373"/>
        <source>Search notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="374"/>
        <source>Decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="375"/>
        <source>Confirm (C)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="376"/>
        <source>Confirm the selected change as a finding (C)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="377"/>
        <source>Reject (R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="378"/>
        <source>Reject the selected change: not a real change of the wall (R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="379"/>
        <source>&amp;Note:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="380"/>
        <source>What was seen; Enter saves the note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="381"/>
        <source>Severi&amp;ty:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="382"/>
        <source>How urgent the finding is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="383"/>
        <source>Dead&amp;line:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="384"/>
        <source>Set a date by which the action is to be done</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="385"/>
        <source>By when the action is to be done (year-month-day)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="386"/>
        <source>&amp;Action:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="387"/>
        <source>What is to be done; Enter saves it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="388"/>
        <source>Hide this message</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="409"/>
        <source>Cannot open the changes: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ChangeListPanel.cpp" line="560"/>
        <source>%n change(s)</source>
        <translation>
            <numerusform>%n change</numerusform>
            <numerusform>%n changes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ChangeListPanel.cpp" line="561"/>
        <source>%1 of %n shown</source>
        <translation>
            <numerusform>%1 of %n shown</numerusform>
            <numerusform>%1 of %n shown</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="562"/>
        <source>No changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="563"/>
        <source>%1: %2 confirmed, %3 rejected, %4 pending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="592"/>
        <source>A dismissed change takes no decision: it is not counted as a change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="594"/>
        <source>No changes loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="595"/>
        <source>Select a change in the list to review it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="608"/>
        <source>Change %1: %2 at %3 m, bearing %4°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="644"/>
        <source>Confirm change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="645"/>
        <source>Reject change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="721"/>
        <source>Edit the note of change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="731"/>
        <source>Edit the action of change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="740"/>
        <source>Set the severity of change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="751"/>
        <source>Remove the deadline of change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="752"/>
        <source>Set the deadline of change %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::DepthRuler</name>
    <message>
        <location filename="../ui/view3d/DepthRuler.cpp" line="101"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/DepthRuler.cpp" line="254"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::DevelopedViewWidget</name>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="44"/>
        <source> N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="46"/>
        <source> E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="48"/>
        <source> S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="50"/>
        <source> W</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="278"/>
        <source>bearing %1%2   depth %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="288"/>
        <source>displacement %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="290"/>
        <source> (gain)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="290"/>
        <source> (loss)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="294"/>
        <source>seen by the reference only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="297"/>
        <source>seen by the current only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="300"/>
        <source>seen by neither campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="306"/>
        <source>change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="323"/>
        <source>No developed view: open two campaigns and run the comparison.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="431"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="437"/>
        <source>depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="469"/>
        <source>%1%2 cm loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="470"/>
        <source>gain +%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="486"/>
        <source>one campaign only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="488"/>
        <source>neither</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="495"/>
        <source>gain (outline)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="496"/>
        <source>loss (outline)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="558"/>
        <source>Fit &amp;width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="559"/>
        <source>All bearings across (double-click the view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="560"/>
        <source>Whole &amp;shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="561"/>
        <source>The whole depth range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="582"/>
        <source>Wall displacement, current against reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="585"/>
        <source>depth %1 to %2 m  %3  unrolled at radius %4 m  %3  cells %5 %6 %7 cm  %3  %8% compared  %3  %n change(s)</source>
        <translation>
            <numerusform>depth %1 to %2 m  %3  unrolled at radius %4 m  %3  cells %5 %6 %7 cm  %3  %8% compared  %3  %n change</numerusform>
            <numerusform>depth %1 to %2 m  %3  unrolled at radius %4 m  %3  cells %5 %6 %7 cm  %3  %8% compared  %3  %n changes</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="575"/>
        <source>Developed view of the shaft wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="667"/>
        <source>Point at the wall for bearing, depth and displacement; click an outline to select its change.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::DismissedPanel</name>
    <message>
        <location filename="../ui/changes/DismissedPanel.cpp" line="132"/>
        <source>Dismissed by the campaigns&apos; points (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/DismissedPanel.cpp" line="134"/>
        <source>Show the changes of the volumes that the campaigns&apos; own points do not show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/DismissedPanel.cpp" line="137"/>
        <source>These differ between the volumes, but the surveys&apos; own points stand out by less than the detection limit there, so they are not counted as changes. Select one to look at it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::JobErrorDialog</name>
    <message>
        <location filename="../ui/jobs/JobErrorDialog.cpp" line="34"/>
        <source>%1 failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobErrorDialog.cpp" line="36"/>
        <source>%1 could not be completed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobErrorDialog.cpp" line="40"/>
        <source>No reason was given.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::JobProgressWidget</name>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="126"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="127"/>
        <source>Stop the running job. Work that is already saved is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="128"/>
        <source>Time since the job started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="137"/>
        <source>Ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="141"/>
        <source>%1: cancelling...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="145"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="148"/>
        <source>%1: done in %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="151"/>
        <source>%1: cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="154"/>
        <source>%1: failed (see the log)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::JobRunner</name>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="163"/>
        <source>%1: cancelled before it started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="232"/>
        <source>%1: started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="270"/>
        <source>%1: finished in %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="274"/>
        <source>%1: cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="278"/>
        <source>unknown error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="281"/>
        <source>%1: failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::JobStage</name>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="11"/>
        <source>aligning</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="12"/>
        <source>fitting the shaft axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="13"/>
        <source>cutting slices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="14"/>
        <source>writing frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="15"/>
        <source>reading frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="16"/>
        <source>extracting mesh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="17"/>
        <source>extracting surface points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="18"/>
        <source>fusing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="19"/>
        <source>reading volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="20"/>
        <source>writing volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="21"/>
        <source>simulating frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="22"/>
        <source>reading cloud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="23"/>
        <source>slicing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="24"/>
        <source>writing mesh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="25"/>
        <source>measuring surface noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="26"/>
        <source>comparing slices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="27"/>
        <source>measuring changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobStages.cpp" line="28"/>
        <source>developed view: displacement</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::LogPanel</name>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="147"/>
        <source>Debug: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="152"/>
        <source>Warning: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="155"/>
        <source>Error: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="255"/>
        <source>&amp;Show:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="256"/>
        <source>Everything (debug)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="257"/>
        <source>Information</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="258"/>
        <source>Warnings and errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="259"/>
        <source>Errors only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="260"/>
        <source>The least important messages to show. Hidden messages are kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="261"/>
        <source>Copy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="262"/>
        <source>Copy the selected lines, or all shown lines, to the clipboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="263"/>
        <source>Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/log/LogPanel.cpp" line="264"/>
        <source>Remove all messages from the panel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::MainWindow</name>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="86"/>
        <source>%1 (%n frame(s))</source>
        <translation>
            <numerusform>%1 (%n frame)</numerusform>
            <numerusform>%1 (%n frames)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="102"/>
        <source>&amp;New project...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="104"/>
        <source>Record the open campaigns, the inspection and the decisions in a project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="105"/>
        <source>&amp;Open project...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="106"/>
        <source>A project file (.swproj) saved earlier</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="107"/>
        <source>&amp;Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="108"/>
        <source>Save project &amp;as...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="109"/>
        <source>Project &amp;details...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="110"/>
        <source>Mine, shaft, compartment and inspector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="111"/>
        <source>&amp;Export report...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="113"/>
        <source>The inspection report as PDF, with the findings as CSV and JSON (Ctrl+E)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="118"/>
        <source>ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="122"/>
        <source>Untitled project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="124"/>
        <source>%1[*] - ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="131"/>
        <source>New project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="160"/>
        <source>New project for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="168"/>
        <location filename="../ui/MainWindowProject.cpp" line="304"/>
        <source>ShaftWatch projects (*.swproj)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="179"/>
        <location filename="../ui/MainWindowProject.cpp" line="201"/>
        <source>Opening the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="188"/>
        <source>Restore unsaved changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="189"/>
        <source>ShaftWatch was closed before the changes to %1 were saved. An autosave from %2 holds them. Restore it? (Otherwise it is deleted.)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="238"/>
        <source>Opened the project %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="241"/>
        <source>Restored the unsaved changes from the autosave</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="248"/>
        <location filename="../ui/MainWindowProject.cpp" line="282"/>
        <source>Loading the project&apos;s inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="259"/>
        <source>Restore unsaved project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="260"/>
        <source>ShaftWatch was closed before an untitled project was saved. Its autosave from %1 holds it. Restore it? (Otherwise it is deleted.)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="297"/>
        <source>inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="303"/>
        <source>Save project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="316"/>
        <source>Saving the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="325"/>
        <source>Saved the project to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="326"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="333"/>
        <source>The untitled project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="334"/>
        <source>The project %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="336"/>
        <source>%1 has changes that are not saved. Save them?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="411"/>
        <source>Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="412"/>
        <source>The project does not match the files on the disk:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="427"/>
        <location filename="../ui/MainWindowProject.cpp" line="438"/>
        <source>Export report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="428"/>
        <source>A report is made from a saved project, which records the site, the inspector and the decisions, so that anyone can check the report against it. Make a project of what is open now?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="440"/>
        <source>PDF documents (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="457"/>
        <source>Writing the report</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindowProject.cpp" line="471"/>
        <source>Report written: %1 (%n page(s)), findings in %2 and %3; fingerprint %4</source>
        <translation>
            <numerusform>Report written: %1 (%n page), findings in %2 and %3; fingerprint %4</numerusform>
            <numerusform>Report written: %1 (%n pages), findings in %2 and %3; fingerprint %4</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindowProject.cpp" line="476"/>
        <source>Report written: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="306"/>
        <source>Slices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="307"/>
        <source>Developed view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="308"/>
        <source>Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="309"/>
        <source>Log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="310"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="311"/>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="312"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="313"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="314"/>
        <source>&amp;Inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="315"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="316"/>
        <source>Open &amp;reference campaign...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="317"/>
        <source>The earlier campaign: the shaft as it was</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="318"/>
        <source>Open &amp;current campaign...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="319"/>
        <source>The later campaign, compared with the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="320"/>
        <source>Open &amp;inspection results...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="321"/>
        <source>A folder written by an earlier inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="322"/>
        <source>&amp;Run inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="323"/>
        <source>Fuse, align and compare the two campaigns (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="324"/>
        <source>&amp;Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="325"/>
        <source>&amp;Settings...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="326"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="327"/>
        <source>&amp;Undo decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="328"/>
        <source>&amp;Redo decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="329"/>
        <source>&amp;Fit all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="330"/>
        <source>Look &amp;down the shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="331"/>
        <source>Look at the &amp;selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="332"/>
        <source>&amp;About ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="348"/>
        <source>Opened the %1 campaign %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="349"/>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="349"/>
        <source>current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="357"/>
        <source>Opening the campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="364"/>
        <source>Reference campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="364"/>
        <source>Current campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="369"/>
        <source>Inspection results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="393"/>
        <source>Run inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="394"/>
        <source>Open a reference and a current campaign first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="403"/>
        <source>Inspection results go to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="407"/>
        <source>Running the inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="415"/>
        <source>Loading the results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="422"/>
        <source>Loading the inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="472"/>
        <source>Opening the change list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="479"/>
        <source>Dismissed by the check against the campaigns&apos; points: a %1 at %2 m, bearing %3°, %4 mm in the volumes but %5 mm in the points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="490"/>
        <source>The developed view needs both volumes of a finished inspection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="645"/>
        <source>About ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="646"/>
        <source>&lt;h3&gt;ShaftWatch %1&lt;/h3&gt;&lt;p&gt;Change detection in vertical mine shafts: two measurement campaigns are fused into truncated signed distance volumes, the later one is aligned to the earlier one, and the shaft wall is compared slice by slice.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="662"/>
        <location filename="../ui/MainWindow.cpp" line="732"/>
        <location filename="../ui/MainWindowProject.cpp" line="166"/>
        <location filename="../ui/MainWindowProject.cpp" line="167"/>
        <source>Open project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="679"/>
        <location filename="../ui/MainWindow.cpp" line="689"/>
        <source>Quit ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="680"/>
        <source>%1 is still running. Cancel it and quit? Steps already finished are kept and are not redone next time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="715"/>
        <source>Project %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="717"/>
        <location filename="../ui/MainWindow.cpp" line="759"/>
        <source>Inspection %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="719"/>
        <source>%1 and %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="762"/>
        <source>Reference: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="764"/>
        <source>shaft %1 m to %2 m (%3 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="767"/>
        <source>No reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="770"/>
        <source>Current: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="772"/>
        <source>no current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="775"/>
        <source>voxel %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="777"/>
        <source>volume %1 m to %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="781"/>
        <source>%n change(s)</source>
        <translation>
            <numerusform>%n change</numerusform>
            <numerusform>%n changes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="784"/>
        <source>%n dismissed by the campaigns&apos; points</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="787"/>
        <source>not compared yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="789"/>
        <source>voxel %1 mm (settings)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ProjectDetailsDialog</name>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="79"/>
        <source>Project details</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="81"/>
        <source>The report names the site and the inspector responsible for the examination. The inspector is also recorded with every decision made from now on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="86"/>
        <source>&amp;Mine:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="87"/>
        <source>&amp;Shaft:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="88"/>
        <source>&amp;Compartment:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="89"/>
        <source>&amp;Inspector:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="90"/>
        <source>e.g. Grube Glückauf</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="91"/>
        <source>e.g. Shaft 2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="92"/>
        <source>optional, e.g. cage compartment north</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/project/ProjectDetailsDialog.cpp" line="93"/>
        <source>name of the responsible inspector</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ReportPdf</name>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="385"/>
        <source>Page %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="383"/>
        <source>Fingerprint %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="420"/>
        <source>ShaftWatch inspection report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="422"/>
        <source>Inspection report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="467"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="100"/>
        <location filename="../ui/report/ReportFigures.cpp" line="519"/>
        <location filename="../ui/report/ReportPdf.cpp" line="470"/>
        <location filename="../ui/report/ReportPdf.cpp" line="608"/>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="473"/>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="94"/>
        <location filename="../ui/report/ReportPdf.cpp" line="476"/>
        <source>gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="94"/>
        <location filename="../ui/report/ReportPdf.cpp" line="476"/>
        <source>loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="363"/>
        <source>bearing (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="365"/>
        <source>depth (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="518"/>
        <source>%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="524"/>
        <location filename="../ui/report/ReportFigures.cpp" line="588"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="608"/>
        <source>Seen from the shaft; relief exaggerated ×%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportFigures.cpp" line="610"/>
        <source>Seen from the shaft; relief to scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="481"/>
        <source>confirmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="483"/>
        <source>rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="487"/>
        <source>pending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="492"/>
        <source>low</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="494"/>
        <source>medium</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="496"/>
        <source>high</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="498"/>
        <source>critical</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="502"/>
        <source>not assessed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="515"/>
        <source>(unnamed)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="573"/>
        <source>Fewest observations, at most</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="593"/>
        <source>automatic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="594"/>
        <source>yes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="594"/>
        <source>no</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="666"/>
        <source>SHAFT INSPECTION REPORT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="671"/>
        <source>Unnamed site</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="674"/>
        <source>Change detection between two surveys of the shaft wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="676"/>
        <source>Survey of %1 compared with the survey of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="681"/>
        <source>Made from an inspection folder, not a project: no decisions are recorded, so every change is pending. This report lists what was detected; it is not a record of an examination and has no sign-off.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="692"/>
        <source>Mine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="693"/>
        <source>Shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="694"/>
        <source>Compartment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="695"/>
        <source>Inspector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="698"/>
        <source>Project</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="698"/>
        <source>Inspection folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="701"/>
        <source>Software</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="702"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1261"/>
        <source>ShaftWatch %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="707"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1232"/>
        <source>Fingerprint</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="711"/>
        <source>Warning: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="648"/>
        <location filename="../ui/report/ReportPdf.cpp" line="650"/>
        <source>Parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="649"/>
        <location filename="../ui/report/ReportPdf.cpp" line="651"/>
        <source>Value</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="720"/>
        <source>No alignment record (aligned/alignment.json) was found in the inspection folder.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="756"/>
        <source>horizontal |Δx, Δy|</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="757"/>
        <source>vertical Δz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="759"/>
        <source>residual RMS</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="770"/>
        <source>depth below the collar (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="780"/>
        <source>Drift correction along the shaft: translation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="782"/>
        <source>correction (cm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="785"/>
        <source>Drift correction along the shaft: rotation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="787"/>
        <source>rotation (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="792"/>
        <source>Registration residual</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="792"/>
        <source>RMS (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="805"/>
        <source>No decisions recorded: all are pending.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="810"/>
        <source>By kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="811"/>
        <source>By status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="812"/>
        <source>By severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="816"/>
        <source>total</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="843"/>
        <source>Detection limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="846"/>
        <source>changes.json records no detection limit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="849"/>
        <source>Threshold used</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="851"/>
        <source>(given)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="851"/>
        <source>(computed: LoD95)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="551"/>
        <location filename="../ui/report/ReportPdf.cpp" line="853"/>
        <source>LoD95</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="517"/>
        <source>surveyed %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="519"/>
        <location filename="../ui/report/ReportPdf.cpp" line="725"/>
        <source>1 frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="521"/>
        <location filename="../ui/report/ReportPdf.cpp" line="726"/>
        <source>%1 frames</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="525"/>
        <source>(directory not found)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="528"/>
        <source>SHA-256 %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="544"/>
        <source>Voxel size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="546"/>
        <source>Truncation distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="548"/>
        <source>Free-space band</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="550"/>
        <source>Detection threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="552"/>
        <source>Smallest threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="554"/>
        <source>Registration error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="27"/>
        <location filename="../ui/report/ReportPdf.cpp" line="555"/>
        <source>measured</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="28"/>
        <source>given</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="556"/>
        <source>Smoothing window</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="558"/>
        <source>Smallest change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="561"/>
        <source>False changes allowed per 100 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="563"/>
        <source>Merge gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="565"/>
        <source>Join gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="567"/>
        <source>Search distance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="569"/>
        <source>Opening radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="571"/>
        <source>Closing radius</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="575"/>
        <source>Weight ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="577"/>
        <source>Typical weight</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="579"/>
        <source>Smallest one-sided area</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="581"/>
        <location filename="../ui/report/ReportPdf.cpp" line="913"/>
        <source>Checked against the points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="603"/>
        <source>automatic (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="610"/>
        <source>%1 m²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="612"/>
        <source>1 voxel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="612"/>
        <source>%1 voxels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="614"/>
        <source>off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="625"/>
        <source>Detection parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="626"/>
        <source>As recorded in changes.json; the key of each is in small type.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="686"/>
        <source>1 change is still pending: the examination is not complete.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="688"/>
        <source>%1 changes are still pending: the examination is not complete.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="696"/>
        <source>Reference survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="697"/>
        <source>Current survey</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="704"/>
        <source>Report made</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="717"/>
        <source>Registration quality</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="728"/>
        <source>The navigation of the current survey drifts along the shaft. Before the comparison, each of its %1 was registered to the reference survey and its pose corrected by a rigid transform (T_fix); %2 converged, %3 degenerate (the wall there did not constrain every direction). The correction reaches %4 and %5 at the bottom of the survey, %6 and %7 at most. Median residual RMS of the registration: %8.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="744"/>
        <source>The frames were profiles, too thin along the shaft to be registered alone; each was registered together with the frames within %1 of it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="748"/>
        <source>%1 of the frames were profiles, too thin along the shaft to be registered alone; each was registered together with the frames within %2 of it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="758"/>
        <source>rotation angle of T_fix</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="761"/>
        <source>degenerate or not converged</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="798"/>
        <source>Summary</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="801"/>
        <source>No change was detected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="802"/>
        <source>1 change was detected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="803"/>
        <source>%1 changes were detected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="854"/>
        <source>%1 = 1.96 × (surface noise + registration)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="856"/>
        <source>Surface noise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="857"/>
        <source>%1 (robust sigma on %2 wall voxels where both surveys agree)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="860"/>
        <source>Registration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="861"/>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="864"/>
        <source>Systematic offset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="868"/>
        <source>False-alarm limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="869"/>
        <source>%1 L above the threshold (area × excess displacement), from the tail of %2 clusters; %3 turned away</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="876"/>
        <source>Sightings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="877"/>
        <source>voxels compared where each survey saw them %1 or more times (three quarters of the walls were seen %2 or more times by the reference, %3 or more by the current)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="888"/>
        <source>every change stands out of both surveys&apos; own points by the threshold or more</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="896"/>
        <source>%1 more in changes.json</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="900"/>
        <source>%1 at %2 m (%3 in the volumes, %4 in the points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="906"/>
        <source>1 change of the volumes dismissed, which the surveys&apos; own points do not show: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="908"/>
        <source>%1 changes of the volumes dismissed, which the surveys&apos; own points do not show: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="917"/>
        <source>Wall compared</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="925"/>
        <source>Changes smaller than the threshold cannot be told from noise and registration error, and are not reported.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="933"/>
        <source>Findings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="938"/>
        <source>Depth below the collar; bearing clockwise from grid north about the shaft axis; size is the box&apos;s length × width on the wall, with the changed area under it; max is the 95th percentile of the wall&apos;s displacement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="984"/>
        <source>The wall unrolled: bearing across (north at 0°, east at 90°), depth down, the current survey&apos;s displacement from the reference in colour (red: gain, blue: loss). Every change is outlined with its id, whatever its status.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="991"/>
        <source>Location of the changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1011"/>
        <source>Confirmed changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1090"/>
        <source>%1 × %2 m on the wall, area %3 m², volume %4 m³</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1119"/>
        <source>Cross-section at the change: reference wall black, current wall orange, an enlarged inset on the right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1126"/>
        <source>Developed view: the wall around the change unrolled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1130"/>
        <source>The same wall in an oblique view, the change&apos;s box outlined</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1137"/>
        <source>Reference survey: the slice through the change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1141"/>
        <source>Current survey (aligned): the same slice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1152"/>
        <source>Rejected changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1205"/>
        <source>Sign-off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1234"/>
        <source>SHA-256 over the campaigns&apos; manifests, changes.json, the parameters and the decisions. Run “shaftwatch report” on the project to check this report: it prints the project&apos;s fingerprint as it is now, and the same fingerprint means that this report matches the project.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="935"/>
        <source>No change above the detection limit was found.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="918"/>
        <source>%1 m²; seen by the reference only %2 m², by the current only %3 m², by both too few times to compare %4 m²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="945"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1155"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1188"/>
        <source>ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="946"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1156"/>
        <source>Depth
(m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="947"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1157"/>
        <source>Bearing
(°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="948"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1158"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1190"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="949"/>
        <source>Size (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="950"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1159"/>
        <source>Max
(mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="951"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1105"/>
        <source>Severity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="952"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1191"/>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="953"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1106"/>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="954"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1108"/>
        <location filename="../ui/report/ReportPdf.cpp" line="1192"/>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="958"/>
        <source>%1&#xa0;×&#xa0;%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="960"/>
        <source>%1&#xa0;m²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="972"/>
        <source>by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1013"/>
        <source>No change has been confirmed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1014"/>
        <source>No decisions recorded: no change is confirmed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1081"/>
        <source>Change %1: %2 at %3 depth, bearing %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1089"/>
        <source>Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1093"/>
        <source>Displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1094"/>
        <source>max %1, mean %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1097"/>
        <source>Score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1098"/>
        <source>Box centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1099"/>
        <source>x %1, y %2, z %3 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1107"/>
        <source>Deadline</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1109"/>
        <source>Decided</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="510"/>
        <source>%1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1145"/>
        <source>The volumes were not available: no developed view or oblique view of the wall around this change.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1160"/>
        <source>Reason</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1161"/>
        <source>Decided by</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1170"/>
        <source>(no reason given)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1176"/>
        <source>No change was rejected.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1181"/>
        <source>Decisions without a change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1182"/>
        <source>These decisions of the project match no change of the inspection (the detection was re-run or its parameters changed). They are not counted above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1189"/>
        <source>Depth (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1208"/>
        <source>No decisions are recorded in an inspection folder: open it as a project, decide on every change, and make the report from the project to sign it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1211"/>
        <source>I have examined the changes listed in this report. The decisions, actions and deadlines above are mine.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1228"/>
        <source>Inspector (name)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1229"/>
        <source>Date</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1230"/>
        <source>Signature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/report/ReportPdf.cpp" line="1260"/>
        <source>Shaft inspection report: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ReviewStore</name>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="48"/>
        <source>change %1 (%2 at %3 m, %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="55"/>
        <location filename="../ui/changes/ReviewStore.cpp" line="70"/>
        <source>%n more</source>
        <translation>
            <numerusform>%n more</numerusform>
            <numerusform>%n more</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="64"/>
        <source>not set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="65"/>
        <source>%1 was %2, now %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="96"/>
        <source>the project</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="127"/>
        <source>%n decision(s) in review.json were made on a detection with other parameters (%1), so none is shown. The file is kept as %2 when you make the first decision.</source>
        <translation>
            <numerusform>%n decision in review.json was made on a detection with other parameters (%1), so it is not shown. The file is kept as %2 when you make the first decision.</numerusform>
            <numerusform>%n decisions in review.json were made on a detection with other parameters (%1), so none is shown. The file is kept as %2 when you make the first decision.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="136"/>
        <source>%n decision(s) in %2 were made on a detection with other parameters (%1), so none is shown. They stay in %2.</source>
        <translation>
            <numerusform>%n decision in %2 was made on a detection with other parameters (%1), so none is shown. It stays in %2.</numerusform>
            <numerusform>%n decisions in %2 were made on a detection with other parameters (%1), so none is shown. They stay in %2.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="145"/>
        <source>The earlier decisions cannot be read: %1. The file is kept as %2 when you make the first decision.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="150"/>
        <source>%n earlier decision(s) match no change of this detection: %1. They stay in %2.</source>
        <translation>
            <numerusform>%n earlier decision matches no change of this detection: %1. It stays in %2.</numerusform>
            <numerusform>%n earlier decisions match no change of this detection: %1. They stay in %2.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="155"/>
        <source>%n decision(s) restored from %1.</source>
        <translation>
            <numerusform>%n decision restored from %1.</numerusform>
            <numerusform>%n decisions restored from %1.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="192"/>
        <source>No changes are open, so there are no decisions to save.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="197"/>
        <source>Cannot keep the earlier decisions: %1 cannot be copied to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="205"/>
        <source>Cannot save the decisions to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::SettingsDialog</name>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="121"/>
        <location filename="../ui/settings/SettingsDialog.cpp" line="209"/>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="193"/>
        <source>= %1 voxels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="196"/>
        <source>a patch of about %1 × %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="197"/>
        <source>every change is reported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="210"/>
        <source>3D model (fusion)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="211"/>
        <source>Change detection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="212"/>
        <source>Interface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="214"/>
        <source>&amp;Voxel size:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="216"/>
        <source>Edge length of the small cubes the 3D model of the shaft is built from. Smaller voxels show finer detail of the wall; halving the size needs about eight times the memory and four times the time. Default: %1 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="223"/>
        <source>&amp;Truncation:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="225"/>
        <source>How far in front of and behind the measured wall one measurement counts. It should be larger than the scanner&apos;s noise and at least two voxels; larger values smooth over thin features such as cables. Default: %1 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="233"/>
        <source>Use the &amp;measured detection limit (LoD95, recommended)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="235"/>
        <source>Report a change only where the two surveys differ by more than their level of detection. It is measured from the surface noise of both surveys and the alignment error, with 95 % confidence.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="238"/>
        <source>&amp;Fixed threshold:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="240"/>
        <source>Report a change wherever the wall moved by more than this distance, whatever the measured noise. Use it to match a fixed tolerance; set below the noise, it reports noise as changes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="246"/>
        <source>Smallest &amp;change:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="247"/>
        <source>Changes covering less wall than this are dropped as noise (loose stones, cables, splinters). Default: %1 m².</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="253"/>
        <source>Changes to the 3D model and the detection apply the next time the inspection runs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="256"/>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="257"/>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="258"/>
        <source>The language of menus and dialogs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="259"/>
        <source>The new language is used as soon as you press OK.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="274"/>
        <source>Set the voxel size, truncation, detection limit and smallest change back to the defaults. The language stays.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ShaftView</name>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="330"/>
        <source>Surface:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="332"/>
        <source>Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="334"/>
        <source>Current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="336"/>
        <source>Displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="337"/>
        <source>Which surface the 3D view shows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="338"/>
        <source>Fit all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="339"/>
        <source>Show the whole shaft (R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="340"/>
        <source>Look down the shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="341"/>
        <source>View from above the collar along the shaft axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="342"/>
        <source>Look at selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="343"/>
        <source>Frame the selected change from inside the shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="344"/>
        <source>Displacement (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="584"/>
        <source>No surface loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="452"/>
        <source>Cannot show the %1 surface: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="453"/>
        <source>current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="453"/>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="352"/>
        <location filename="../ui/view3d/ShaftView.cpp" line="543"/>
        <source>gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="352"/>
        <location filename="../ui/view3d/ShaftView.cpp" line="544"/>
        <source>loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="582"/>
        <source>Preparing the 3D surface...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="784"/>
        <source>Slice %1 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::SliceViewer</name>
    <message>
        <location filename="../ui/slice/SliceFrame.cpp" line="113"/>
        <source>Cannot extract the slice at z = %1 m: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="196"/>
        <source>Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="198"/>
        <source>Current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="200"/>
        <source>Difference (current %1 reference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="214"/>
        <source>No reference volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="215"/>
        <source>No current volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="217"/>
        <source>Needs a reference and a current volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="219"/>
        <source>Voxel sizes differ (%1 cm and %2 cm): no difference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="223"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="333"/>
        <source>Loading…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="225"/>
        <source>No data at this depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="438"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="439"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="795"/>
        <source>%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="442"/>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="461"/>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="465"/>
        <source>north up, east right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="478"/>
        <source>Signed distance to the wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="479"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="853"/>
        <source>unobserved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="480"/>
        <source>%1%2 mm rock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="481"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="497"/>
        <source>%1%2 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="482"/>
        <source>wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="483"/>
        <source>free +%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="484"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="500"/>
        <source>+%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="494"/>
        <source>Current %1 reference, where both saw the voxel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="495"/>
        <source>not in both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="496"/>
        <source>%1%2 mm gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="499"/>
        <source>loss +%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="603"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="604"/>
        <source>Depth below the collar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="605"/>
        <source>&amp;Depth:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="606"/>
        <source>&amp;Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="607"/>
        <source>Show the whole shaft cross-section (double-click a pane)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="807"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="792"/>
        <source>Depth %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="793"/>
        <source>No volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="796"/>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="797"/>
        <source>Wheel, %1%2: 1 layer (%3)  ·  PgUp/PgDn: %4 layers (%5 m)  ·  Ctrl+wheel: zoom  ·  drag: pan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="805"/>
        <source>Depth %1 to %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="842"/>
        <source>Point at a pane for the values under the cursor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="847"/>
        <source>x %1 m, y %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="850"/>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="856"/>
        <source> (truncated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="860"/>
        <source>reference %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="864"/>
        <source>current %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="869"/>
        <source>not seen by both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="871"/>
        <source> (gain)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="871"/>
        <source> (loss)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="872"/>
        <source>difference %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="874"/>
        <source>change %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::Translation</name>
    <message>
        <location filename="../ui/settings/Translation.cpp" line="101"/>
        <source>No Qt translation for %1 in %2: standard dialogs stay English (install the package qt6-translations-l10n).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
