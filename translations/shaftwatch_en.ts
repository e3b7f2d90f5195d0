<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_GB">
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/Application.cpp" line="48"/>
        <source>loading %1 did not finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="52"/>
        <source>the inspection did not finish</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="54"/>
        <source>a step failed (see the log)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="56"/>
        <source>there is no change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="66"/>
        <source>cannot write the screenshot %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="101"/>
        <source>ShaftWatch: change detection in mine shafts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="105"/>
        <source>Open the reference campaign DIR.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="108"/>
        <source>Open the current campaign DIR.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="111"/>
        <source>Show the inspection results in DIR.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="114"/>
        <source>Write the inspection run by --run into DIR.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="117"/>
        <source>Run the inspection of the two campaigns.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="118"/>
        <source>Select change N.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="121"/>
        <source>Show the slice at depth D metres.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="125"/>
        <source>When the steps are done, save the window to FILE (PNG) and quit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="128"/>
        <source>Interface language: en or de.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="132"/>
        <source>Reference campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="134"/>
        <source>Current campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="150"/>
        <source>--select needs a change number (1, 2, ...), not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="159"/>
        <source>--depth needs metres, not &quot;%1&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="164"/>
        <source>--run needs --reference DIR and --current DIR</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/Application.cpp" line="96"/>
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
        <location filename="../ui/view3d/ChangeBoxes.cpp" line="243"/>
        <source>#%1  %2, %3, %4 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ChangeListModel</name>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="134"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="137"/>
        <source>%1°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="142"/>
        <source>%1 m²</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="144"/>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="186"/>
        <source>Gain: material added to the shaft&apos;s free space</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="187"/>
        <source>Loss: material removed from the wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="189"/>
        <source>Footprint on the wall: %1 m²
Box: %2 × %3 × %4 m
Volume: %5 m³</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="196"/>
        <source>Displacement of the wall: %1 mm (95th percentile), %2 mm on average</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="200"/>
        <location filename="../ui/changes/ChangeListModel.cpp" line="251"/>
        <source>How far the change stands above the detection limit (0 to 1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="215"/>
        <source>ID</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="217"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="219"/>
        <source>Bearing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="221"/>
        <source>Kind</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="223"/>
        <source>Size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="225"/>
        <source>Max. disp.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="227"/>
        <source>Score</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="229"/>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="231"/>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="239"/>
        <source>Change number, 1, 2, ... by depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="241"/>
        <source>Depth of the change&apos;s centre below the collar (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="243"/>
        <source>Bearing of the change about the shaft axis, clockwise from north (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="245"/>
        <source>Gain: material added to the shaft&apos;s free space; loss: material removed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="247"/>
        <source>Footprint on the wall (m²); the box extents are in the cell&apos;s tooltip</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="249"/>
        <source>Largest displacement of the wall (95th percentile, mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="253"/>
        <source>The inspector&apos;s decision: pending, confirmed or rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="255"/>
        <source>The inspector&apos;s note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="275"/>
        <source>Gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="275"/>
        <source>Loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="281"/>
        <source>Confirmed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="283"/>
        <source>Rejected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="287"/>
        <source>Pending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="291"/>
        <source>gain</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="292"/>
        <source>loss</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="298"/>
        <source>confirmed</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="300"/>
        <source>rejected</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="304"/>
        <source>pending</source>
        <comment>within a sentence</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="373"/>
        <source>Not reviewed yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="375"/>
        <source>an unnamed inspector</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="378"/>
        <source>%1 UTC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="382"/>
        <source>Confirmed by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="383"/>
        <source>Confirmed by %1 on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="385"/>
        <source>Rejected by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="385"/>
        <source>Rejected by %1 on %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="389"/>
        <source>Pending; last edited by %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListModel.cpp" line="390"/>
        <source>Pending; last edited by %1 on %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ChangeListPanel</name>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="219"/>
        <source>All kinds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="220"/>
        <source>Show gains, losses or both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="223"/>
        <source>Any status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="224"/>
        <source>Show the changes with this decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="228"/>
        <source>Score ≥ </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="229"/>
        <source>Hide changes that stand less far above the detection limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="230"/>
        <source>Search notes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="231"/>
        <source>Decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="232"/>
        <source>Confirm (C)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="233"/>
        <source>Confirm the selected change as a finding (C)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="234"/>
        <source>Reject (R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="235"/>
        <source>Reject the selected change: not a real change of the wall (R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="236"/>
        <source>&amp;Note:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="237"/>
        <source>What was seen; Enter saves the note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="238"/>
        <source>Hide this message</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="255"/>
        <source>Cannot open the changes: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ChangeListPanel.cpp" line="363"/>
        <source>%n change(s)</source>
        <translation>
            <numerusform>%n change</numerusform>
            <numerusform>%n changes</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ChangeListPanel.cpp" line="364"/>
        <source>%1 of %n shown</source>
        <translation>
            <numerusform>%1 of %n shown</numerusform>
            <numerusform>%1 of %n shown</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="365"/>
        <source>No changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="366"/>
        <source>%1: %2 confirmed, %3 rejected, %4 pending</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="390"/>
        <source>No changes loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="391"/>
        <source>Select a change in the list to review it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="399"/>
        <source>Change %1: %2 at %3 m, bearing %4°</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="426"/>
        <source>Confirm change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="427"/>
        <source>Reject change %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ChangeListPanel.cpp" line="464"/>
        <source>Edit the note of change %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::DepthRuler</name>
    <message>
        <location filename="../ui/view3d/DepthRuler.cpp" line="65"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/DepthRuler.cpp" line="248"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::DevelopedViewWidget</name>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="43"/>
        <source> N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="45"/>
        <source> E</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="47"/>
        <source> S</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="49"/>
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
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="430"/>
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
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="523"/>
        <source>Fit &amp;width</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="524"/>
        <source>All bearings across (double-click the view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="525"/>
        <source>Whole &amp;shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="526"/>
        <source>The whole depth range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="569"/>
        <source>Wall displacement, current against reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="574"/>
        <source>depth %1 to %2 m  %3  unrolled at radius %4 m  %3  cells %5 %6 %7 cm  %3  %8% compared  %3  %n change(s)</source>
        <translation>
            <numerusform>depth %1 to %2 m  %3  unrolled at radius %4 m  %3  cells %5 %6 %7 cm  %3  %8% compared  %3  %n change</numerusform>
            <numerusform>depth %1 to %2 m  %3  unrolled at radius %4 m  %3  cells %5 %6 %7 cm  %3  %8% compared  %3  %n changes</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="591"/>
        <source>Developed view of the shaft wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/developed/DevelopedViewWidget.cpp" line="648"/>
        <source>Point at the wall for bearing, depth and displacement; click an outline to select its change.</source>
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
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="125"/>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="126"/>
        <source>Stop the running job. Work that is already saved is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="127"/>
        <source>Time since the job started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="136"/>
        <source>Ready</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="140"/>
        <source>%1: cancelling...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="144"/>
        <source>%1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="147"/>
        <source>%1: done in %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="150"/>
        <source>%1: cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobProgressWidget.cpp" line="153"/>
        <source>%1: failed (see the log)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::JobRunner</name>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="162"/>
        <source>%1: cancelled before it started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="229"/>
        <source>%1: started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="265"/>
        <source>%1: finished in %2 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="269"/>
        <source>%1: cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="273"/>
        <source>unknown error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/jobs/JobRunner.cpp" line="276"/>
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
        <location filename="../ui/MainWindow.cpp" line="78"/>
        <source>%1 (%n frame(s))</source>
        <translation>
            <numerusform>%1 (%n frame)</numerusform>
            <numerusform>%1 (%n frames)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="263"/>
        <source>ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="264"/>
        <source>Slices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="265"/>
        <source>Developed view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="266"/>
        <source>Changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="267"/>
        <source>Log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="268"/>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="269"/>
        <source>Open &amp;recent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="270"/>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="271"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="272"/>
        <source>&amp;Inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="273"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="274"/>
        <source>Open &amp;reference campaign...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="275"/>
        <source>The earlier campaign: the shaft as it was</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="276"/>
        <source>Open &amp;current campaign...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="277"/>
        <source>The later campaign, compared with the reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="278"/>
        <source>Open &amp;inspection results...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="279"/>
        <source>A folder written by an earlier inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="280"/>
        <source>&amp;Run inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="281"/>
        <source>Fuse, align and compare the two campaigns (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="282"/>
        <source>&amp;Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="283"/>
        <source>&amp;Settings...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="284"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="285"/>
        <source>&amp;Undo decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="286"/>
        <source>&amp;Redo decision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="287"/>
        <source>&amp;Fit all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="288"/>
        <source>Look &amp;down the shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="289"/>
        <source>Look at the &amp;selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="290"/>
        <source>&amp;About ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="305"/>
        <source>Opened the %1 campaign %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="306"/>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="306"/>
        <source>current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="314"/>
        <source>Opening the campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="321"/>
        <source>Reference campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="321"/>
        <source>Current campaign</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="326"/>
        <source>Inspection results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="344"/>
        <source>Run inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="345"/>
        <source>Open a reference and a current campaign first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="354"/>
        <source>Inspection results go to %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="355"/>
        <source>Running the inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="359"/>
        <source>Loading the results</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="363"/>
        <source>Loading the inspection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="404"/>
        <source>Opening the change list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="412"/>
        <source>The developed view needs both volumes of a finished inspection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="504"/>
        <source>About ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="505"/>
        <source>&lt;h3&gt;ShaftWatch %1&lt;/h3&gt;&lt;p&gt;Change detection in vertical mine shafts: two measurement campaigns are fused into truncated signed distance volumes, the later one is aligned to the earlier one, and the shaft wall is compared slice by slice.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="534"/>
        <source>Quit ShaftWatch</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="535"/>
        <source>%1 is still running. Cancel it and quit? Steps already finished are kept and are not redone next time.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="566"/>
        <location filename="../ui/MainWindow.cpp" line="606"/>
        <source>Inspection %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="568"/>
        <source>%1 and %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="609"/>
        <source>Reference: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="611"/>
        <source>shaft %1 m to %2 m (%3 m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="616"/>
        <source>No reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="619"/>
        <source>Current: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="621"/>
        <source>no current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="624"/>
        <source>voxel %1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="627"/>
        <source>volume %1 m to %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/MainWindow.cpp" line="629"/>
        <source>%n change(s)</source>
        <translation>
            <numerusform>%n change</numerusform>
            <numerusform>%n changes</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="631"/>
        <source>not compared yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="633"/>
        <source>voxel %1 mm (settings)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ReviewStore</name>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="47"/>
        <source>change %1 (%2 at %3 m, %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="54"/>
        <location filename="../ui/changes/ReviewStore.cpp" line="69"/>
        <source>%n more</source>
        <translation>
            <numerusform>%n more</numerusform>
            <numerusform>%n more</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="63"/>
        <source>not set</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="64"/>
        <source>%1 was %2, now %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="106"/>
        <source>%n decision(s) in review.json were made on a detection with other parameters (%1), so none is shown. The file is kept as %2 when you make the first decision.</source>
        <translation>
            <numerusform>%n decision in review.json was made on a detection with other parameters (%1), so it is not shown. The file is kept as %2 when you make the first decision.</numerusform>
            <numerusform>%n decisions in review.json were made on a detection with other parameters (%1), so none is shown. The file is kept as %2 when you make the first decision.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="114"/>
        <source>The earlier decisions cannot be read: %1. The file is kept as %2 when you make the first decision.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="121"/>
        <source>%n earlier decision(s) match no change of this detection: %1. They stay in review.json.</source>
        <translation>
            <numerusform>%n earlier decision matches no change of this detection: %1. It stays in review.json.</numerusform>
            <numerusform>%n earlier decisions match no change of this detection: %1. They stay in review.json.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/changes/ReviewStore.cpp" line="126"/>
        <source>%n decision(s) restored from review.json.</source>
        <translation>
            <numerusform>%n decision restored from review.json.</numerusform>
            <numerusform>%n decisions restored from review.json.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="143"/>
        <source>No changes are open, so there are no decisions to save.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="147"/>
        <source>Cannot keep the earlier decisions: %1 cannot be copied to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/changes/ReviewStore.cpp" line="156"/>
        <source>Cannot save the decisions to %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::SettingsDialog</name>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="119"/>
        <location filename="../ui/settings/SettingsDialog.cpp" line="206"/>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="190"/>
        <source>= %1 voxels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="193"/>
        <source>a patch of about %1 × %1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="194"/>
        <source>every change is reported</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="207"/>
        <source>3D model (fusion)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="208"/>
        <source>Change detection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="209"/>
        <source>Interface</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="211"/>
        <source>&amp;Voxel size:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="213"/>
        <source>Edge length of the small cubes the 3D model of the shaft is built from. Smaller voxels show finer detail of the wall; halving the size needs about eight times the memory and four times the time. Default: %1 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="220"/>
        <source>&amp;Truncation:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="222"/>
        <source>How far in front of and behind the measured wall one measurement counts. It should be larger than the scanner&apos;s noise and at least two voxels; larger values smooth over thin features such as cables. Default: %1 mm.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="230"/>
        <source>Use the &amp;measured detection limit (LoD95, recommended)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="232"/>
        <source>Report a change only where the two surveys differ by more than their level of detection. It is measured from the surface noise of both surveys and the alignment error, with 95 % confidence.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="235"/>
        <source>&amp;Fixed threshold:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="237"/>
        <source>Report a change wherever the wall moved by more than this distance, whatever the measured noise. Use it to match a fixed tolerance; set below the noise, it reports noise as changes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="243"/>
        <source>Smallest &amp;change:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="244"/>
        <source>Changes covering less wall than this are dropped as noise (loose stones, cables, splinters). Default: %1 m².</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="250"/>
        <source>Changes to the 3D model and the detection apply the next time the inspection runs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="253"/>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="254"/>
        <source>System default</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="255"/>
        <source>The language of menus and dialogs.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="256"/>
        <source>The new language is used as soon as you press OK.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/settings/SettingsDialog.cpp" line="271"/>
        <source>Set the voxel size, truncation, detection limit and smallest change back to the defaults. The language stays.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::ShaftView</name>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="136"/>
        <source>Surface:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="138"/>
        <source>Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="139"/>
        <source>Current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="140"/>
        <source>Displacement</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="141"/>
        <source>Which surface the 3D view shows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="147"/>
        <source>Fit all</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="148"/>
        <source>Show the whole shaft (R)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="149"/>
        <source>Look down the shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="150"/>
        <source>View from above the collar along the shaft axis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="152"/>
        <source>Look at selection</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="153"/>
        <source>Frame the selected change from inside the shaft</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="238"/>
        <source>Displacement (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="275"/>
        <location filename="../ui/view3d/ShaftView.cpp" line="521"/>
        <source>No surface loaded</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="390"/>
        <source>Cannot show the %1 surface: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="391"/>
        <source>current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="391"/>
        <source>reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="480"/>
        <source>gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="481"/>
        <source>loss</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="519"/>
        <source>Preparing the 3D surface...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/view3d/ShaftView.cpp" line="711"/>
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
        <location filename="../ui/slice/SliceViewer.cpp" line="198"/>
        <source>Reference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="200"/>
        <source>Current</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="202"/>
        <source>Difference (current %1 reference)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="216"/>
        <source>No reference volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="217"/>
        <source>No current volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="219"/>
        <source>Needs a reference and a current volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="221"/>
        <source>Voxel sizes differ (%1 cm and %2 cm): no difference</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="225"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="322"/>
        <source>Loading…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="227"/>
        <source>No data at this depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="426"/>
        <source>%1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="427"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="758"/>
        <source>%1 cm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="430"/>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="449"/>
        <source>N</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="453"/>
        <source>north up, east right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="466"/>
        <source>Signed distance to the wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="467"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="819"/>
        <source>unobserved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="468"/>
        <source>%1%2 mm rock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="469"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="485"/>
        <source>%1%2 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="470"/>
        <source>wall</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="471"/>
        <source>free +%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="472"/>
        <location filename="../ui/slice/SliceViewer.cpp" line="488"/>
        <source>+%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="482"/>
        <source>Current %1 reference, where both saw the voxel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="483"/>
        <source>not in both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="484"/>
        <source>%1%2 mm gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="487"/>
        <source>loss +%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="525"/>
        <source> m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="528"/>
        <source>Depth below the collar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="529"/>
        <source>&amp;Depth:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="536"/>
        <source>&amp;Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="538"/>
        <source>Show the whole shaft cross-section (double-click a pane)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="547"/>
        <source>Depth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="757"/>
        <source>Depth %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="757"/>
        <source>No volume</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="759"/>
        <source>%1 mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="760"/>
        <source>Wheel, %1%2: 1 layer (%3)  ·  PgUp/PgDn: %4 layers (%5 m)  ·  Ctrl+wheel: zoom  ·  drag: pan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="767"/>
        <source>Depth %1 to %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="805"/>
        <source>Point at a pane for the values under the cursor.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="813"/>
        <source>x %1 m, y %2 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="816"/>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="822"/>
        <source> (truncated)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="826"/>
        <source>reference %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="830"/>
        <source>current %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="835"/>
        <source>not seen by both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="837"/>
        <source> (gain)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="837"/>
        <source> (loss)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="838"/>
        <source>difference %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/slice/SliceViewer.cpp" line="840"/>
        <source>change %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sw::ui::Translation</name>
    <message>
        <location filename="../ui/settings/Translation.cpp" line="75"/>
        <source>No Qt translation for %1 in %2: standard dialogs stay English (install the package qt6-translations-l10n).</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
