<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T04:12:53.203155+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/i80.nod.xml"/>
        <edge-files value="src/i80.edg.xml"/>
        <connection-files value="src/i80.con.xml"/>
    </input>

    <output>
        <output-file value="i80.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <report>
        <no-warnings value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-200.00,-50.00,700.00,0.00" origBoundary="-200.00,-50.00,700.00,0.00" projParameter="!"/>

    <edge id=":m0_0" function="internal">
        <lane id=":m0_0_0" index="0" speed="24.59" length="3.00" shape="-1.50,-20.82 1.50,-20.80"/>
    </edge>
    <edge id=":m0_1" function="internal">
        <lane id=":m0_1_0" index="0" speed="29.06" length="3.00" shape="-1.50,-17.60 1.50,-17.60"/>
        <lane id=":m0_1_1" index="1" speed="29.06" length="3.00" shape="-1.50,-14.40 1.50,-14.40"/>
        <lane id=":m0_1_2" index="2" speed="29.06" length="3.00" shape="-1.50,-11.20 1.50,-11.20"/>
        <lane id=":m0_1_3" index="3" speed="29.06" length="3.00" shape="-1.50,-8.00 1.50,-8.00"/>
        <lane id=":m0_1_4" index="4" speed="29.06" length="3.00" shape="-1.50,-4.80 1.50,-4.80"/>
        <lane id=":m0_1_5" index="5" allow="emergency authority hov bus" speed="29.06" length="3.00" shape="-1.50,-1.60 1.50,-1.60"/>
    </edge>
    <edge id=":m1_0" function="internal">
        <lane id=":m1_0_0" index="0" speed="29.06" length="8.00" shape="196.00,-17.60 204.00,-17.60"/>
        <lane id=":m1_0_1" index="1" speed="29.06" length="8.00" shape="196.00,-14.40 204.00,-14.40"/>
        <lane id=":m1_0_2" index="2" speed="29.06" length="8.00" shape="196.00,-11.20 204.00,-11.20"/>
        <lane id=":m1_0_3" index="3" speed="29.06" length="8.00" shape="196.00,-8.00 204.00,-8.00"/>
        <lane id=":m1_0_4" index="4" speed="29.06" length="8.00" shape="196.00,-4.80 204.00,-4.80"/>
        <lane id=":m1_0_5" index="5" allow="emergency authority hov bus" speed="29.06" length="8.00" shape="196.00,-1.60 204.00,-1.60"/>
    </edge>
    <edge id=":m2_0" function="internal">
        <lane id=":m2_0_0" index="0" speed="29.06" length="0.10" shape="500.00,-17.60 500.00,-17.60"/>
        <lane id=":m2_0_1" index="1" speed="29.06" length="0.10" shape="500.00,-14.40 500.00,-14.40"/>
        <lane id=":m2_0_2" index="2" speed="29.06" length="0.10" shape="500.00,-11.20 500.00,-11.20"/>
        <lane id=":m2_0_3" index="3" speed="29.06" length="0.10" shape="500.00,-8.00 500.00,-8.00"/>
        <lane id=":m2_0_4" index="4" speed="29.06" length="0.10" shape="500.00,-4.80 500.00,-4.80"/>
        <lane id=":m2_0_5" index="5" allow="emergency authority hov bus" speed="29.06" length="0.10" shape="500.00,-1.60 500.00,-1.60"/>
    </edge>

    <edge id="i80_down" from="m2" to="dn" priority="10">
        <lane id="i80_down_0" index="0" speed="29.06" length="200.00" shape="500.00,-17.60 700.00,-17.60"/>
        <lane id="i80_down_1" index="1" speed="29.06" length="200.00" shape="500.00,-14.40 700.00,-14.40"/>
        <lane id="i80_down_2" index="2" speed="29.06" length="200.00" shape="500.00,-11.20 700.00,-11.20"/>
        <lane id="i80_down_3" index="3" speed="29.06" length="200.00" shape="500.00,-8.00 700.00,-8.00"/>
        <lane id="i80_down_4" index="4" speed="29.06" length="200.00" shape="500.00,-4.80 700.00,-4.80"/>
        <lane id="i80_down_5" index="5" allow="emergency authority hov bus" speed="29.06" length="200.00" shape="500.00,-1.60 700.00,-1.60"/>
    </edge>
    <edge id="i80_main" from="m1" to="m2" priority="10">
        <lane id="i80_main_0" index="0" speed="29.06" length="296.00" shape="204.00,-17.60 500.00,-17.60"/>
        <lane id="i80_main_1" index="1" speed="29.06" length="296.00" shape="204.00,-14.40 500.00,-14.40"/>
        <lane id="i80_main_2" index="2" speed="29.06" length="296.00" shape="204.00,-11.20 500.00,-11.20"/>
        <lane id="i80_main_3" index="3" speed="29.06" length="296.00" shape="204.00,-8.00 500.00,-8.00"/>
        <lane id="i80_main_4" index="4" speed="29.06" length="296.00" shape="204.00,-4.80 500.00,-4.80"/>
        <lane id="i80_main_5" index="5" allow="emergency authority hov bus" speed="29.06" length="296.00" shape="204.00,-1.60 500.00,-1.60"/>
    </edge>
    <edge id="i80_merge" from="m0" to="m1" priority="10">
        <lane id="i80_merge_0" index="0" speed="29.06" length="194.50" acceleration="1" shape="1.50,-20.80 196.00,-20.80"/>
        <lane id="i80_merge_1" index="1" speed="29.06" length="194.50" shape="1.50,-17.60 196.00,-17.60"/>
        <lane id="i80_merge_2" index="2" speed="29.06" length="194.50" shape="1.50,-14.40 196.00,-14.40"/>
        <lane id="i80_merge_3" index="3" speed="29.06" length="194.50" shape="1.50,-11.20 196.00,-11.20"/>
        <lane id="i80_merge_4" index="4" speed="29.06" length="194.50" shape="1.50,-8.00 196.00,-8.00"/>
        <lane id="i80_merge_5" index="5" speed="29.06" length="194.50" shape="1.50,-4.80 196.00,-4.80"/>
        <lane id="i80_merge_6" index="6" allow="emergency authority hov bus" speed="29.06" length="194.50" shape="1.50,-1.60 196.00,-1.60"/>
    </edge>
    <edge id="i80_up" from="up" to="m0" priority="10">
        <lane id="i80_up_0" index="0" speed="29.06" length="198.50" shape="-200.00,-17.60 -1.50,-17.60"/>
        <lane id="i80_up_1" index="1" speed="29.06" length="198.50" shape="-200.00,-14.40 -1.50,-14.40"/>
        <lane id="i80_up_2" index="2" speed="29.06" length="198.50" shape="-200.00,-11.20 -1.50,-11.20"/>
        <lane id="i80_up_3" index="3" speed="29.06" length="198.50" shape="-200.00,-8.00 -1.50,-8.00"/>
        <lane id="i80_up_4" index="4" speed="29.06" length="198.50" shape="-200.00,-4.80 -1.50,-4.80"/>
        <lane id="i80_up_5" index="5" allow="emergency authority hov bus" speed="29.06" length="198.50" shape="-200.00,-1.60 -1.50,-1.60"/>
    </edge>
    <edge id="powell_on" from="powell" to="m0" priority="5" spreadType="center" shape="-150.00,-50.00 -70.00,-26.00 -25.00,-21.20 0.00,-20.80">
        <lane id="powell_on_0" index="0" speed="20.12" length="152.28" shape="-150.00,-50.00 -70.00,-26.00 -25.00,-21.20 -1.50,-20.82"/>
    </edge>

    <junction id="dn" type="dead_end" x="700.00" y="0.00" incLanes="i80_down_0 i80_down_1 i80_down_2 i80_down_3 i80_down_4 i80_down_5" intLanes="" shape="700.00,-19.20 700.00,0.00"/>
    <junction id="m0" type="priority" x="0.00" y="0.00" incLanes="powell_on_0 i80_up_0 i80_up_1 i80_up_2 i80_up_3 i80_up_4 i80_up_5" intLanes=":m0_0_0 :m0_1_0 :m0_1_1 :m0_1_2 :m0_1_3 :m0_1_4 :m0_1_5" shape="1.50,0.00 1.50,-22.40 -1.50,-22.42 -1.50,0.00">
        <request index="0" response="0000000" foes="0000000" cont="0"/>
        <request index="1" response="0000000" foes="0000000" cont="0"/>
        <request index="2" response="0000000" foes="0000000" cont="0"/>
        <request index="3" response="0000000" foes="0000000" cont="0"/>
        <request index="4" response="0000000" foes="0000000" cont="0"/>
        <request index="5" response="0000000" foes="0000000" cont="0"/>
        <request index="6" response="0000000" foes="0000000" cont="0"/>
    </junction>
    <junction id="m1" type="priority" x="200.00" y="0.00" incLanes="i80_merge_0 i80_merge_1 i80_merge_2 i80_merge_3 i80_merge_4 i80_merge_5 i80_merge_6" intLanes=":m1_0_0 :m1_0_1 :m1_0_2 :m1_0_3 :m1_0_4 :m1_0_5" shape="204.00,0.00 204.00,-19.20 200.97,-20.03 199.03,-21.57 197.79,-22.16 196.00,-22.40 196.00,0.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="m2" type="priority" x="500.00" y="0.00" incLanes="i80_main_0 i80_main_1 i80_main_2 i80_main_3 i80_main_4 i80_main_5" intLanes=":m2_0_0 :m2_0_1 :m2_0_2 :m2_0_3 :m2_0_4 :m2_0_5" shape="500.00,0.00 500.00,-19.20 500.00,0.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="powell" type="dead_end" x="-150.00" y="-50.00" incLanes="" intLanes="" shape="-150.46,-48.47 -149.54,-51.53"/>
    <junction id="up" type="dead_end" x="-200.00" y="0.00" incLanes="" intLanes="" shape="-200.00,0.00 -200.00,-19.20"/>

    <connection from="i80_main" to="i80_down" fromLane="0" toLane="0" via=":m2_0_0" dir="s" state="M"/>
    <connection from="i80_main" to="i80_down" fromLane="1" toLane="1" via=":m2_0_1" dir="s" state="M"/>
    <connection from="i80_main" to="i80_down" fromLane="2" toLane="2" via=":m2_0_2" dir="s" state="M"/>
    <connection from="i80_main" to="i80_down" fromLane="3" toLane="3" via=":m2_0_3" dir="s" state="M"/>
    <connection from="i80_main" to="i80_down" fromLane="4" toLane="4" via=":m2_0_4" dir="s" state="M"/>
    <connection from="i80_main" to="i80_down" fromLane="5" toLane="5" via=":m2_0_5" dir="s" state="M"/>
    <connection from="i80_merge" to="i80_main" fromLane="1" toLane="0" via=":m1_0_0" dir="s" state="M"/>
    <connection from="i80_merge" to="i80_main" fromLane="2" toLane="1" via=":m1_0_1" dir="s" state="M"/>
    <connection from="i80_merge" to="i80_main" fromLane="3" toLane="2" via=":m1_0_2" dir="s" state="M"/>
    <connection from="i80_merge" to="i80_main" fromLane="4" toLane="3" via=":m1_0_3" dir="s" state="M"/>
    <connection from="i80_merge" to="i80_main" fromLane="5" toLane="4" via=":m1_0_4" dir="s" state="M"/>
    <connection from="i80_merge" to="i80_main" fromLane="6" toLane="5" via=":m1_0_5" dir="s" state="M"/>
    <connection from="i80_up" to="i80_merge" fromLane="0" toLane="1" via=":m0_1_0" dir="s" state="M"/>
    <connection from="i80_up" to="i80_merge" fromLane="1" toLane="2" via=":m0_1_1" dir="s" state="M"/>
    <connection from="i80_up" to="i80_merge" fromLane="2" toLane="3" via=":m0_1_2" dir="s" state="M"/>
    <connection from="i80_up" to="i80_merge" fromLane="3" toLane="4" via=":m0_1_3" dir="s" state="M"/>
    <connection from="i80_up" to="i80_merge" fromLane="4" toLane="5" via=":m0_1_4" dir="s" state="M"/>
    <connection from="i80_up" to="i80_merge" fromLane="5" toLane="6" via=":m0_1_5" dir="s" state="M"/>
    <connection from="powell_on" to="i80_merge" fromLane="0" toLane="0" via=":m0_0_0" dir="s" state="M"/>

    <connection from=":m0_0" to="i80_merge" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m0_1" to="i80_merge" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":m0_1" to="i80_merge" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":m0_1" to="i80_merge" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":m0_1" to="i80_merge" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":m0_1" to="i80_merge" fromLane="4" toLane="5" dir="s" state="M"/>
    <connection from=":m0_1" to="i80_merge" fromLane="5" toLane="6" dir="s" state="M"/>
    <connection from=":m1_0" to="i80_main" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m1_0" to="i80_main" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m1_0" to="i80_main" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m1_0" to="i80_main" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":m1_0" to="i80_main" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":m1_0" to="i80_main" fromLane="5" toLane="5" dir="s" state="M"/>
    <connection from=":m2_0" to="i80_down" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":m2_0" to="i80_down" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":m2_0" to="i80_down" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":m2_0" to="i80_down" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":m2_0" to="i80_down" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":m2_0" to="i80_down" fromLane="5" toLane="5" dir="s" state="M"/>

</net>
