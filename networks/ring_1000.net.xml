<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T04:12:31.874157+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="src/ring_1000.nod.xml"/>
        <edge-files value="src/ring_1000.edg.xml"/>
    </input>

    <output>
        <output-file value="ring_1000.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-157.57,-157.57,157.57,157.57" origBoundary="-157.57,-157.57,157.57,157.57" projParameter="!"/>

    <edge id=":n0_0" function="internal">
        <lane id=":n0_0_0" index="0" speed="30.00" length="0.11" shape="159.17,-0.05 159.17,0.05"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="30.00" length="0.10" shape="112.59,112.51 112.51,112.59"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="30.00" length="0.11" shape="0.05,159.17 -0.05,159.17"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="30.00" length="0.10" shape="-112.51,112.59 -112.59,112.51"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="30.00" length="0.11" shape="-159.17,0.05 -159.17,-0.05"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="30.00" length="0.10" shape="-112.59,-112.51 -112.51,-112.59"/>
    </edge>
    <edge id=":n6_0" function="internal">
        <lane id=":n6_0_0" index="0" speed="30.00" length="0.11" shape="-0.05,-159.17 0.05,-159.17"/>
    </edge>
    <edge id=":n7_0" function="internal">
        <lane id=":n7_0_0" index="0" speed="30.00" length="0.10" shape="112.51,-112.59 112.59,-112.51"/>
    </edge>

    <edge id="ring_1000_0" from="n0" to="n1" priority="10" shape="157.57,0.00 157.23,10.31 156.22,20.57 154.54,30.74 152.20,40.78 149.21,50.65 145.58,60.30 141.32,69.69 136.46,78.79 131.02,87.54 125.01,95.92 118.47,103.90 111.42,111.42">
        <lane id="ring_1000_0_0" index="0" speed="30.00" length="124.89" shape="159.17,0.05 158.83,10.41 157.81,20.78 156.11,31.05 153.75,41.19 150.73,51.16 147.06,60.91 142.76,70.40 137.85,79.59 132.35,88.43 126.28,96.89 119.67,104.96 112.59,112.51"/>
    </edge>
    <edge id="ring_1000_1" from="n1" to="n2" priority="10" shape="111.42,111.42 103.90,118.47 95.92,125.01 87.54,131.02 78.79,136.46 69.69,141.32 60.30,145.58 50.65,149.21 40.78,152.20 30.74,154.54 20.57,156.22 10.31,157.23 0.00,157.57">
        <lane id="ring_1000_1_0" index="0" speed="30.00" length="124.89" shape="112.51,112.59 104.96,119.67 96.89,126.28 88.43,132.35 79.59,137.85 70.40,142.76 60.91,147.06 51.16,150.73 41.19,153.75 31.05,156.11 20.78,157.81 10.41,158.83 0.05,159.17"/>
    </edge>
    <edge id="ring_1000_2" from="n2" to="n3" priority="10" shape="0.00,157.57 -10.31,157.23 -20.57,156.22 -30.74,154.54 -40.78,152.20 -50.65,149.21 -60.30,145.58 -69.69,141.32 -78.79,136.46 -87.54,131.02 -95.92,125.01 -103.90,118.47 -111.42,111.42">
        <lane id="ring_1000_2_0" index="0" speed="30.00" length="124.89" shape="-0.05,159.17 -10.41,158.83 -20.78,157.81 -31.05,156.11 -41.19,153.75 -51.16,150.73 -60.91,147.06 -70.40,142.76 -79.59,137.85 -88.43,132.35 -96.89,126.28 -104.96,119.67 -112.51,112.59"/>
    </edge>
    <edge id="ring_1000_3" from="n3" to="n4" priority="10" shape="-111.42,111.42 -118.47,103.90 -125.01,95.92 -131.02,87.54 -136.46,78.79 -141.32,69.69 -145.58,60.30 -149.21,50.65 -152.20,40.78 -154.54,30.74 -156.22,20.57 -157.23,10.31 -157.57,0.00">
        <lane id="ring_1000_3_0" index="0" speed="30.00" length="124.89" shape="-112.59,112.51 -119.67,104.96 -126.28,96.89 -132.35,88.43 -137.85,79.59 -142.76,70.40 -147.06,60.91 -150.73,51.16 -153.75,41.19 -156.11,31.05 -157.81,20.78 -158.83,10.41 -159.17,0.05"/>
    </edge>
    <edge id="ring_1000_4" from="n4" to="n5" priority="10" shape="-157.57,0.00 -157.23,-10.31 -156.22,-20.57 -154.54,-30.74 -152.20,-40.78 -149.21,-50.65 -145.58,-60.30 -141.32,-69.69 -136.46,-78.79 -131.02,-87.54 -125.01,-95.92 -118.47,-103.90 -111.42,-111.42">
        <lane id="ring_1000_4_0" index="0" speed="30.00" length="124.89" shape="-159.17,-0.05 -158.83,-10.41 -157.81,-20.78 -156.11,-31.05 -153.75,-41.19 -150.73,-51.16 -147.06,-60.91 -142.76,-70.40 -137.85,-79.59 -132.35,-88.43 -126.28,-96.89 -119.67,-104.96 -112.59,-112.51"/>
    </edge>
    <edge id="ring_1000_5" from="n5" to="n6" priority="10" shape="-111.42,-111.42 -103.90,-118.47 -95.92,-125.01 -87.54,-131.02 -78.79,-136.46 -69.69,-141.32 -60.30,-145.58 -50.65,-149.21 -40.78,-152.20 -30.74,-154.54 -20.57,-156.22 -10.31,-157.23 0.00,-157.57">
        <lane id="ring_1000_5_0" index="0" speed="30.00" length="124.89" shape="-112.51,-112.59 -104.96,-119.67 -96.89,-126.28 -88.43,-132.35 -79.59,-137.85 -70.40,-142.76 -60.91,-147.06 -51.16,-150.73 -41.19,-153.75 -31.05,-156.11 -20.78,-157.81 -10.41,-158.83 -0.05,-159.17"/>
    </edge>
    <edge id="ring_1000_6" from="n6" to="n7" priority="10" shape="0.00,-157.57 10.31,-157.23 20.57,-156.22 30.74,-154.54 40.78,-152.20 50.65,-149.21 60.30,-145.58 69.69,-141.32 78.79,-136.46 87.54,-131.02 95.92,-125.01 103.90,-118.47 111.42,-111.42">
        <lane id="ring_1000_6_0" index="0" speed="30.00" length="124.89" shape="0.05,-159.17 10.41,-158.83 20.78,-157.81 31.05,-156.11 41.19,-153.75 51.16,-150.73 60.91,-147.06 70.40,-142.76 79.59,-137.85 88.43,-132.35 96.89,-126.28 104.96,-119.67 112.51,-112.59"/>
    </edge>
    <edge id="ring_1000_7" from="n7" to="n0" priority="10" shape="111.42,-111.42 118.47,-103.90 125.01,-95.92 131.02,-87.54 136.46,-78.79 141.32,-69.69 145.58,-60.30 149.21,-50.65 152.20,-40.78 154.54,-30.74 156.22,-20.57 157.23,-10.31 157.57,0.00">
        <lane id="ring_1000_7_0" index="0" speed="30.00" length="124.89" shape="112.59,-112.51 119.67,-104.96 126.28,-96.89 132.35,-88.43 137.85,-79.59 142.76,-70.40 147.06,-60.91 150.73,-51.16 153.75,-41.19 156.11,-31.05 157.81,-20.78 158.83,-10.41 159.17,-0.05"/>
    </edge>

    <junction id="n0" type="priority" x="157.57" y="0.00" incLanes="ring_1000_7_0" intLanes=":n0_0_0" shape="160.77,-0.11 157.57,0.00 160.77,0.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n1" type="priority" x="111.42" y="111.42" incLanes="ring_1000_0_0" intLanes=":n1_0_0" shape="113.75,113.61 111.42,111.42 113.61,113.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="0.00" y="157.57" incLanes="ring_1000_1_0" intLanes=":n2_0_0" shape="0.11,160.77 -0.00,157.57 -0.11,160.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="-111.42" y="111.42" incLanes="ring_1000_2_0" intLanes=":n3_0_0" shape="-113.61,113.75 -111.42,111.42 -113.75,113.61">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="-157.57" y="0.00" incLanes="ring_1000_3_0" intLanes=":n4_0_0" shape="-160.77,0.11 -157.57,-0.00 -160.77,-0.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n5" type="priority" x="-111.42" y="-111.42" incLanes="ring_1000_4_0" intLanes=":n5_0_0" shape="-111.42,-111.42 -113.61,-113.75 -113.75,-113.61">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n6" type="priority" x="0.00" y="-157.57" incLanes="ring_1000_5_0" intLanes=":n6_0_0" shape="-0.00,-157.57 0.11,-160.77 -0.11,-160.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n7" type="priority" x="111.42" y="-111.42" incLanes="ring_1000_6_0" intLanes=":n7_0_0" shape="111.42,-111.42 113.75,-113.61 113.61,-113.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <connection from="ring_1000_0" to="ring_1000_1" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>
    <connection from="ring_1000_1" to="ring_1000_2" fromLane="0" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="ring_1000_2" to="ring_1000_3" fromLane="0" toLane="0" via=":n3_0_0" dir="s" state="M"/>
    <connection from="ring_1000_3" to="ring_1000_4" fromLane="0" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="ring_1000_4" to="ring_1000_5" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="M"/>
    <connection from="ring_1000_5" to="ring_1000_6" fromLane="0" toLane="0" via=":n6_0_0" dir="s" state="M"/>
    <connection from="ring_1000_6" to="ring_1000_7" fromLane="0" toLane="0" via=":n7_0_0" dir="s" state="M"/>
    <connection from="ring_1000_7" to="ring_1000_0" fromLane="0" toLane="0" via=":n0_0_0" dir="s" state="M"/>

    <connection from=":n0_0" to="ring_1000_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_0" to="ring_1000_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="ring_1000_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_0" to="ring_1000_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="ring_1000_4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_0" to="ring_1000_5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n6_0" to="ring_1000_6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n7_0" to="ring_1000_7" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
