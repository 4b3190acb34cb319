<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T04:12:59.085983+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/us101.nod.xml"/>
        <edge-files value="src/us101.edg.xml"/>
        <connection-files value="src/us101.con.xml"/>
    </input>

    <output>
        <output-file value="us101.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-200.00,-50.00,840.00,0.00" origBoundary="-200.00,-50.00,840.00,0.00" projParameter="!"/>

    <edge id=":a_0" function="internal">
        <lane id=":a_0_0" index="0" speed="29.06" length="0.10" shape="0.00,-14.40 0.00,-14.40"/>
        <lane id=":a_0_1" index="1" speed="29.06" length="0.10" shape="0.00,-11.20 0.00,-11.20"/>
        <lane id=":a_0_2" index="2" speed="29.06" length="0.10" shape="0.00,-8.00 0.00,-8.00"/>
        <lane id=":a_0_3" index="3" speed="29.06" length="0.10" shape="0.00,-4.80 0.00,-4.80"/>
        <lane id=":a_0_4" index="4" speed="29.06" length="0.10" shape="0.00,-1.60 0.00,-1.60"/>
    </edge>
    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="24.59" length="3.00" shape="128.50,-17.62 131.50,-17.60"/>
    </edge>
    <edge id=":b_1" function="internal">
        <lane id=":b_1_0" index="0" speed="29.06" length="3.00" shape="128.50,-14.40 131.50,-14.40"/>
        <lane id=":b_1_1" index="1" speed="29.06" length="3.00" shape="128.50,-11.20 131.50,-11.20"/>
        <lane id=":b_1_2" index="2" speed="29.06" length="3.00" shape="128.50,-8.00 131.50,-8.00"/>
        <lane id=":b_1_3" index="3" speed="29.06" length="3.00" shape="128.50,-4.80 131.50,-4.80"/>
        <lane id=":b_1_4" index="4" speed="29.06" length="3.00" shape="128.50,-1.60 131.50,-1.60"/>
    </edge>
    <edge id=":c_0" function="internal">
        <lane id=":c_0_0" index="0" speed="24.59" length="2.87" shape="428.57,-17.60 431.43,-17.62"/>
    </edge>
    <edge id=":c_1" function="internal">
        <lane id=":c_1_0" index="0" speed="29.06" length="3.02" shape="428.57,-14.40 431.48,-14.40"/>
        <lane id=":c_1_1" index="1" speed="29.06" length="3.02" shape="428.57,-11.20 431.54,-11.20"/>
        <lane id=":c_1_2" index="2" speed="29.06" length="3.02" shape="428.57,-8.00 431.59,-8.00"/>
        <lane id=":c_1_3" index="3" speed="29.06" length="3.02" shape="428.57,-4.80 431.64,-4.80"/>
        <lane id=":c_1_4" index="4" speed="29.06" length="3.02" shape="428.57,-1.60 431.69,-1.60"/>
    </edge>
    <edge id=":d_0" function="internal">
        <lane id=":d_0_0" index="0" speed="29.06" length="0.10" shape="640.00,-14.40 640.00,-14.40"/>
        <lane id=":d_0_1" index="1" speed="29.06" length="0.10" shape="640.00,-11.20 640.00,-11.20"/>
        <lane id=":d_0_2" index="2" speed="29.06" length="0.10" shape="640.00,-8.00 640.00,-8.00"/>
        <lane id=":d_0_3" index="3" speed="29.06" length="0.10" shape="640.00,-4.80 640.00,-4.80"/>
        <lane id=":d_0_4" index="4" speed="29.06" length="0.10" shape="640.00,-1.60 640.00,-1.60"/>
    </edge>

    <edge id="cahuenga_off" from="c" to="cahuenga" priority="5" spreadType="center" shape="430.00,-17.60 455.00,-18.00 500.00,-23.00 580.00,-50.00">
        <lane id="cahuenga_off_0" index="0" speed="20.12" length="153.28" shape="431.43,-17.62 455.00,-18.00 500.00,-23.00 580.00,-50.00"/>
    </edge>
    <edge id="us101_aux" from="b" to="c" priority="10">
        <lane id="us101_aux_0" index="0" speed="29.06" length="297.07" acceleration="1" shape="131.50,-17.60 428.57,-17.60"/>
        <lane id="us101_aux_1" index="1" speed="29.06" length="297.07" shape="131.50,-14.40 428.57,-14.40"/>
        <lane id="us101_aux_2" index="2" speed="29.06" length="297.07" shape="131.50,-11.20 428.57,-11.20"/>
        <lane id="us101_aux_3" index="3" speed="29.06" length="297.07" shape="131.50,-8.00 428.57,-8.00"/>
        <lane id="us101_aux_4" index="4" speed="29.06" length="297.07" shape="131.50,-4.80 428.57,-4.80"/>
        <lane id="us101_aux_5" index="5" speed="29.06" length="297.07" shape="131.50,-1.60 428.57,-1.60"/>
    </edge>
    <edge id="us101_down" from="d" to="dn" priority="10">
        <lane id="us101_down_0" index="0" speed="29.06" length="200.00" shape="640.00,-14.40 840.00,-14.40"/>
        <lane id="us101_down_1" index="1" speed="29.06" length="200.00" shape="640.00,-11.20 840.00,-11.20"/>
        <lane id="us101_down_2" index="2" speed="29.06" length="200.00" shape="640.00,-8.00 840.00,-8.00"/>
        <lane id="us101_down_3" index="3" speed="29.06" length="200.00" shape="640.00,-4.80 840.00,-4.80"/>
        <lane id="us101_down_4" index="4" speed="29.06" length="200.00" shape="640.00,-1.60 840.00,-1.60"/>
    </edge>
    <edge id="us101_s1" from="a" to="b" priority="10">
        <lane id="us101_s1_0" index="0" speed="29.06" length="128.50" shape="0.00,-14.40 128.50,-14.40"/>
        <lane id="us101_s1_1" index="1" speed="29.06" length="128.50" shape="0.00,-11.20 128.50,-11.20"/>
        <lane id="us101_s1_2" index="2" speed="29.06" length="128.50" shape="0.00,-8.00 128.50,-8.00"/>
        <lane id="us101_s1_3" index="3" speed="29.06" length="128.50" shape="0.00,-4.80 128.50,-4.80"/>
        <lane id="us101_s1_4" index="4" speed="29.06" length="128.50" shape="0.00,-1.60 128.50,-1.60"/>
    </edge>
    <edge id="us101_s3" from="c" to="d" priority="10">
        <lane id="us101_s3_0" index="0" speed="29.06" length="208.41" shape="431.48,-14.40 640.00,-14.40"/>
        <lane id="us101_s3_1" index="1" speed="29.06" length="208.41" shape="431.54,-11.20 640.00,-11.20"/>
        <lane id="us101_s3_2" index="2" speed="29.06" length="208.41" shape="431.59,-8.00 640.00,-8.00"/>
        <lane id="us101_s3_3" index="3" speed="29.06" length="208.41" shape="431.64,-4.80 640.00,-4.80"/>
        <lane id="us101_s3_4" index="4" speed="29.06" length="208.41" shape="431.69,-1.60 640.00,-1.60"/>
    </edge>
    <edge id="us101_up" from="up" to="a" priority="10">
        <lane id="us101_up_0" index="0" speed="29.06" length="200.00" shape="-200.00,-14.40 0.00,-14.40"/>
        <lane id="us101_up_1" index="1" speed="29.06" length="200.00" shape="-200.00,-11.20 0.00,-11.20"/>
        <lane id="us101_up_2" index="2" speed="29.06" length="200.00" shape="-200.00,-8.00 0.00,-8.00"/>
        <lane id="us101_up_3" index="3" speed="29.06" length="200.00" shape="-200.00,-4.80 0.00,-4.80"/>
        <lane id="us101_up_4" index="4" speed="29.06" length="200.00" shape="-200.00,-1.60 0.00,-1.60"/>
    </edge>
    <edge id="ventura_on" from="ventura" to="b" priority="5" spreadType="center" shape="-20.00,-50.00 60.00,-23.00 105.00,-18.00 130.00,-17.60">
        <lane id="ventura_on_0" index="0" speed="20.12" length="153.21" shape="-20.00,-50.00 60.00,-23.00 105.00,-18.00 128.50,-17.62"/>
    </edge>

    <junction id="a" type="priority" x="0.00" y="0.00" incLanes="us101_up_0 us101_up_1 us101_up_2 us101_up_3 us101_up_4" intLanes=":a_0_0 :a_0_1 :a_0_2 :a_0_3 :a_0_4" shape="0.00,0.00 0.00,-16.00 0.00,0.00">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="b" type="priority" x="130.00" y="0.00" incLanes="ventura_on_0 us101_s1_0 us101_s1_1 us101_s1_2 us101_s1_3 us101_s1_4" intLanes=":b_0_0 :b_1_0 :b_1_1 :b_1_2 :b_1_3 :b_1_4" shape="131.50,0.00 131.50,-19.20 128.50,-19.22 128.50,0.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="c" type="priority" x="430.00" y="0.00" incLanes="us101_aux_0 us101_aux_1 us101_aux_2 us101_aux_3 us101_aux_4 us101_aux_5" intLanes=":c_0_0 :c_1_0 :c_1_1 :c_1_2 :c_1_3 :c_1_4" shape="431.71,0.00 431.41,-19.22 428.57,-19.20 428.57,0.00">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="000000" foes="000000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="cahuenga" type="dead_end" x="580.00" y="-50.00" incLanes="cahuenga_off_0" intLanes="" shape="579.49,-51.52 580.51,-48.48"/>
    <junction id="d" type="priority" x="640.00" y="0.00" incLanes="us101_s3_0 us101_s3_1 us101_s3_2 us101_s3_3 us101_s3_4" intLanes=":d_0_0 :d_0_1 :d_0_2 :d_0_3 :d_0_4" shape="640.00,0.00 640.00,-16.00 640.00,0.00">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="dn" type="dead_end" x="840.00" y="0.00" incLanes="us101_down_0 us101_down_1 us101_down_2 us101_down_3 us101_down_4" intLanes="" shape="840.00,-16.00 840.00,0.00"/>
    <junction id="up" type="dead_end" x="-200.00" y="0.00" incLanes="" intLanes="" shape="-200.00,0.00 -200.00,-16.00"/>
    <junction id="ventura" type="dead_end" x="-20.00" y="-50.00" incLanes="" intLanes="" shape="-20.51,-48.48 -19.49,-51.52"/>

    <connection from="us101_aux" to="cahuenga_off" fromLane="0" toLane="0" via=":c_0_0" dir="s" state="M"/>
    <connection from="us101_aux" to="us101_s3" fromLane="1" toLane="0" via=":c_1_0" dir="s" state="M"/>
    <connection from="us101_aux" to="us101_s3" fromLane="2" toLane="1" via=":c_1_1" dir="s" state="M"/>
    <connection from="us101_aux" to="us101_s3" fromLane="3" toLane="2" via=":c_1_2" dir="s" state="M"/>
    <connection from="us101_aux" to="us101_s3" fromLane="4" toLane="3" via=":c_1_3" dir="s" state="M"/>
    <connection from="us101_aux" to="us101_s3" fromLane="5" toLane="4" via=":c_1_4" dir="s" state="M"/>
    <connection from="us101_s1" to="us101_aux" fromLane="0" toLane="1" via=":b_1_0" dir="s" state="M"/>
    <connection from="us101_s1" to="us101_aux" fromLane="1" toLane="2" via=":b_1_1" dir="s" state="M"/>
    <connection from="us101_s1" to="us101_aux" fromLane="2" toLane="3" via=":b_1_2" dir="s" state="M"/>
    <connection from="us101_s1" to="us101_aux" fromLane="3" toLane="4" via=":b_1_3" dir="s" state="M"/>
    <connection from="us101_s1" to="us101_aux" fromLane="4" toLane="5" via=":b_1_4" dir="s" state="M"/>
    <connection from="us101_s3" to="us101_down" fromLane="0" toLane="0" via=":d_0_0" dir="s" state="M"/>
    <connection from="us101_s3" to="us101_down" fromLane="1" toLane="1" via=":d_0_1" dir="s" state="M"/>
    <connection from="us101_s3" to="us101_down" fromLane="2" toLane="2" via=":d_0_2" dir="s" state="M"/>
    <connection from="us101_s3" to="us101_down" fromLane="3" toLane="3" via=":d_0_3" dir="s" state="M"/>
    <connection from="us101_s3" to="us101_down" fromLane="4" toLane="4" via=":d_0_4" dir="s" state="M"/>
    <connection from="us101_up" to="us101_s1" fromLane="0" toLane="0" via=":a_0_0" dir="s" state="M"/>
    <connection from="us101_up" to="us101_s1" fromLane="1" toLane="1" via=":a_0_1" dir="s" state="M"/>
    <connection from="us101_up" to="us101_s1" fromLane="2" toLane="2" via=":a_0_2" dir="s" state="M"/>
    <connection from="us101_up" to="us101_s1" fromLane="3" toLane="3" via=":a_0_3" dir="s" state="M"/>
    <connection from="us101_up" to="us101_s1" fromLane="4" toLane="4" via=":a_0_4" dir="s" state="M"/>
    <connection from="ventura_on" to="us101_aux" fromLane="0" toLane="0" via=":b_0_0" dir="s" state="M"/>

    <connection from=":a_0" to="us101_s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":a_0" to="us101_s1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":a_0" to="us101_s1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":a_0" to="us101_s1" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":a_0" to="us101_s1" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":b_0" to="us101_aux" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_1" to="us101_aux" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":b_1" to="us101_aux" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":b_1" to="us101_aux" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":b_1" to="us101_aux" fromLane="3" toLane="4" dir="s" state="M"/>
    <connection from=":b_1" to="us101_aux" fromLane="4" toLane="5" dir="s" state="M"/>
    <connection from=":c_0" to="cahuenga_off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_1" to="us101_s3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c_1" to="us101_s3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":c_1" to="us101_s3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":c_1" to="us101_s3" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":c_1" to="us101_s3" fromLane="4" toLane="4" dir="s" state="M"/>
    <connection from=":d_0" to="us101_down" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":d_0" to="us101_down" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":d_0" to="us101_down" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":d_0" to="us101_down" fromLane="3" toLane="3" dir="s" state="M"/>
    <connection from=":d_0" to="us101_down" fromLane="4" toLane="4" dir="s" state="M"/>

</net>
