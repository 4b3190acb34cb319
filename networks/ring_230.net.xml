<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T04:12:31.430093+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/ring_230.nod.xml"/>
        <edge-files value="src/ring_230.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_230.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-35.01,-35.01,35.01,35.01" origBoundary="-35.01,-35.01,35.01,35.01" projParameter="!"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" speed="30.00" length="0.10" shape="36.61,-0.05 36.61,0.05"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="30.00" length="0.11" shape="25.93,25.85 25.85,25.93"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="30.00" length="0.10" shape="0.05,36.61 -0.05,36.61"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="30.00" length="0.11" shape="-25.85,25.93 -25.93,25.85"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="30.00" length="0.10" shape="-36.61,0.05 -36.61,-0.05"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="30.00" length="0.11" shape="-25.93,-25.85 -25.85,-25.93"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="30.00" length="0.10" shape="-0.05,-36.61 0.05,-36.61"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" speed="30.00" length="0.11" shape="25.85,-25.93 25.93,-25.85"/>
    </edge>

    <edge id="ring_230_0" from="n0" to="n1" priority="10" shape="35.01,0.00 34.94,2.29 34.71,4.57 34.34,6.83 33.82,9.06 33.16,11.26 32.35,13.40 31.40,15.49 30.32,17.51 29.11,19.45 27.78,21.32 26.32,23.09 24.76,24.76">
        <lane id="ring_230_0_0" index="0" speed="30.00" length="28.65" shape="36.61,0.05 36.54,2.39 36.30,4.78 35.91,7.14 35.37,9.47 34.68,11.77 33.83,14.01 32.84,16.20 31.71,18.31 30.44,20.34 29.05,22.29 27.52,24.15 25.93,25.85"/>
    </edge>
    <edge id="ring_230_1" from="n1" to="n2" priority="10" shape="24.76,24.76 23.09,26.32 21.32,27.78 19.45,29.11 17.51,30.32 15.49,31.40 13.40,32.35 11.26,33.16 9.06,33.82 6.83,34.34 4.57,34.71 2.29,34.94 0.00,35.01">
        <lane id="ring_230_1_0" index="0" speed="30.00" length="28.65" shape="25.85,25.93 24.15,27.52 22.29,29.05 20.34,30.44 18.31,31.71 16.20,32.84 14.01,33.83 11.77,34.68 9.47,35.37 7.14,35.91 4.78,36.30 2.39,36.54 0.05,36.61"/>
    </edge>
    <edge id="ring_230_2" from="n2" to="n3" priority="10" shape="0.00,35.01 -2.29,34.94 -4.57,34.71 -6.83,34.34 -9.06,33.82 -11.26,33.16 -13.40,32.35 -15.49,31.40 -17.51,30.32 -19.45,29.11 -21.32,27.78 -23.09,26.32 -24.76,24.76">
        <lane id="ring_230_2_0" index="0" speed="30.00" length="28.65" shape="-0.05,36.61 -2.39,36.54 -4.78,36.30 -7.14,35.91 -9.47,35.37 -11.77,34.68 -14.01,33.83 -16.20,32.84 -18.31,31.71 -20.34,30.44 -22.29,29.05 -24.15,27.52 -25.85,25.93"/>
    </edge>
    <edge id="ring_230_3" from="n3" to="n4" priority="10" shape="-24.76,24.76 -26.32,23.09 -27.78,21.32 -29.11,19.45 -30.32,17.51 -31.40,15.49 -32.35,13.40 -33.16,11.26 -33.82,9.06 -34.34,6.83 -34.71,4.57 -34.94,2.29 -35.01,0.00">
        <lane id="ring_230_3_0" index="0" speed="30.00" length="28.65" shape="-25.93,25.85 -27.52,24.15 -29.05,22.29 -30.44,20.34 -31.71,18.31 -32.84,16.20 -33.83,14.01 -34.68,11.77 -35.37,9.47 -35.91,7.14 -36.30,4.78 -36.54,2.39 -36.61,0.05"/>
    </edge>
    <edge id="ring_230_4" from="n4" to="n5" priority="10" shape="-35.01,0.00 -34.94,-2.29 -34.71,-4.57 -34.34,-6.83 -33.82,-9.06 -33.16,-11.26 -32.35,-13.40 -31.40,-15.49 -30.32,-17.51 -29.11,-19.45 -27.78,-21.32 -26.32,-23.09 -24.76,-24.76">
        <lane id="ring_230_4_0" index="0" speed="30.00" length="28.65" shape="-36.61,-0.05 -36.54,-2.39 -36.30,-4.78 -35.91,-7.14 -35.37,-9.47 -34.68,-11.77 -33.83,-14.01 -32.84,-16.20 -31.71,-18.31 -30.44,-20.34 -29.05,-22.29 -27.52,-24.15 -25.93,-25.85"/>
    </edge>
    <edge id="ring_230_5" from="n5" to="n6" priority="10" shape="-24.76,-24.76 -23.09,-26.32 -21.32,-27.78 -19.45,-29.11 -17.51,-30.32 -15.49,-31.40 -13.40,-32.35 -11.26,-33.16 -9.06,-33.82 -6.83,-34.34 -4.57,-34.71 -2.29,-34.94 0.00,-35.01">
        <lane id="ring_230_5_0" index="0" speed="30.00" length="28.65" shape="-25.85,-25.93 -24.15,-27.52 -22.29,-29.05 -20.34,-30.44 -18.31,-31.71 -16.20,-32.84 -14.01,-33.83 -11.77,-34.68 -9.47,-35.37 -7.14,-35.91 -4.78,-36.30 -2.39,-36.54 -0.05,-36.61"/>
    </edge>
    <edge id="ring_230_6" from="n6" to="n7" priority="10" shape="0.00,-35.01 2.29,-34.94 4.57,-34.71 6.83,-34.34 9.06,-33.82 11.26,-33.16 13.40,-32.35 15.49,-31.40 17.51,-30.32 19.45,-29.11 21.32,-27.78 23.09,-26.32 24.76,-24.76">
        <lane id="ring_230_6_0" index="0" speed="30.00" length="28.65" shape="0.05,-36.61 2.39,-36.54 4.78,-36.30 7.14,-35.91 9.47,-35.37 11.77,-34.68 14.01,-33.83 16.20,-32.84 18.31,-31.71 20.34,-30.44 22.29,-29.05 24.15,-27.52 25.85,-25.93"/>
    </edge>
    <edge id="ring_230_7" from="n7" to="n0" priority="10" shape="24.76,-24.76 26.32,-23.09 27.78,-21.32 29.11,-19.45 30.32,-17.51 31.40,-15.49 32.35,-13.40 33.16,-11.26 33.82,-9.06 34.34,-6.83 34.71,-4.57 34.94,-2.29 35.01,0.00">
        <lane id="ring_230_7_0" index="0" speed="30.00" length="28.65" shape="25.93,-25.85 27.52,-24.15 29.05,-22.29 30.44,-20.34 31.71,-18.31 32.84,-16.20 33.83,-14.01 34.68,-11.77 35.37,-9.47 35.91,-7.14 36.30,-4.78 36.54,-2.39 36.61,-0.05"/>
    </edge>

    <junction id="n0" type="priority" x="35.01" y="0.00" incLanes="ring_230_7_0" intLanes=":n0_0_0" shape="38.21,-0.10 35.01,0.00 38.21,0.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="24.76" y="24.76" incLanes="ring_230_0_0" intLanes=":n1_0_0" shape="27.10,26.94 24.76,24.76 26.94,27.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="0.00" y="35.01" incLanes="ring_230_1_0" intLanes=":n2_0_0" shape="0.10,38.21 -0.00,35.01 -0.10,38.21">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="-24.76" y="24.76" incLanes="ring_230_2_0" intLanes=":n3_0_0" shape="-26.94,27.10 -24.76,24.76 -27.10,26.94">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="-35.01" y="0.00" incLanes="ring_230_3_0" intLanes=":n4_0_0" shape="-38.21,0.10 -35.01,-0.00 -38.21,-0.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="-24.76" y="-24.76" incLanes="ring_230_4_0" intLanes=":n5_0_0" shape="-24.76,-24.76 -26.94,-27.10 -27.10,-26.94">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="0.00" y="-35.01" incLanes="ring_230_5_0" intLanes=":n6_0_0" shape="-0.00,-35.01 0.10,-38.21 -0.10,-38.21">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n7" type="priority" x="24.76" y="-24.76" incLanes="ring_230_6_0" intLanes=":n7_0_0" shape="24.76,-24.76 27.10,-26.94 26.94,-27.10">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="ring_230_0" to="ring_230_1" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="ring_230_1" to="ring_230_2" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="ring_230_2" to="ring_230_3" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="ring_230_3" to="ring_230_4" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="ring_230_4" to="ring_230_5" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="M"/>
    <connection from="ring_230_5" to="ring_230_6" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="ring_230_6" to="ring_230_7" fromLane="0" toLane="0" via=":n7_0_0" dir="s" state="M"/>
    <connection from="ring_230_7" to="ring_230_0" fromLane="0" toLane="0" via=":n0_0_0" dir="s" state="M"/>

    <connection from=":n0_0" to="ring_230_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="ring_230_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="ring_230_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="ring_230_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="ring_230_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_0" to="ring_230_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="ring_230_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_0" to="ring_230_7" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
