<?xml version="1.0" encoding="UTF-8"?>


<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,-90.00,3700.00,0.00" origBoundary="0.00,-90.00,3700.00,0.00" projParameter="!"/>

    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" speed="27.77" length="3.39" shape="961.22,-11.62 962.20,-11.38 962.88,-11.25 963.57,-11.21 964.57,-11.20"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" speed="33.33" length="3.40" shape="961.17,-8.00 964.57,-8.00"/>
        <lane id=":n1_1_1" index="1" speed="33.33" length="3.40" shape="961.17,-4.80 964.57,-4.80"/>
        <lane id=":n1_1_2" index="2" speed="33.33" length="3.40" shape="961.17,-1.60 964.57,-1.60"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" speed="33.33" length="8.00" shape="1296.00,-8.00 1304.00,-8.00"/>
        <lane id=":n2_0_1" index="1" speed="33.33" length="8.00" shape="1296.00,-4.80 1304.00,-4.80"/>
        <lane id=":n2_0_2" index="2" speed="33.33" length="8.00" shape="1296.00,-1.60 1304.00,-1.60"/>
    </edge>
    <edge id=":n3_0" function="internal">
        <lane id=":n3_0_0" index="0" speed="27.77" length="20.85" shape="2020.48,-8.00 2027.35,-8.47 2032.72,-9.61 2037.05,-10.97 2040.81,-12.15"/>
    </edge>
    <edge id=":n3_1" function="internal">
        <lane id=":n3_1_0" index="0" speed="33.33" length="20.85" shape="2020.48,-8.00 2041.33,-8.00"/>
        <lane id=":n3_1_1" index="1" speed="33.33" length="20.85" shape="2020.48,-4.80 2041.33,-4.80"/>
        <lane id=":n3_1_2" index="2" speed="33.33" length="20.85" shape="2020.48,-1.60 2041.33,-1.60"/>
    </edge>
    <edge id=":n4_0" function="internal">
        <lane id=":n4_0_0" index="0" speed="30.55" length="8.00" shape="2596.00,-4.80 2604.00,-4.80"/>
        <lane id=":n4_0_1" index="1" speed="30.55" length="8.00" shape="2596.00,-1.60 2604.00,-1.60"/>
    </edge>
    <edge id=":n5_0" function="internal">
        <lane id=":n5_0_0" index="0" speed="25.00" length="20.84" shape="3171.64,-8.95 3175.45,-7.77 3179.86,-6.41 3185.25,-5.27 3191.96,-4.80"/>
    </edge>
    <edge id=":n5_1" function="internal">
        <lane id=":n5_1_0" index="0" speed="27.78" length="20.85" shape="3171.11,-4.80 3191.96,-4.80"/>
        <lane id=":n5_1_1" index="1" speed="27.78" length="20.85" shape="3171.11,-1.60 3191.96,-1.60"/>
    </edge>

    <edge id="link_in" from="z0" to="n5" priority="5">
        <lane id="link_in_0" index="0" speed="22.22" length="331.69" shape="2850.40,-91.55 3171.64,-8.95"/>
    </edge>
    <edge id="mw_a" from="n0" to="n1" priority="10">
        <lane id="mw_a_0" index="0" speed="33.33" length="961.17" shape="0.00,-8.00 961.17,-8.00"/>
        <lane id="mw_a_1" index="1" speed="33.33" length="961.17" shape="0.00,-4.80 961.17,-4.80"/>
        <lane id="mw_a_2" index="2" speed="33.33" length="961.17" shape="0.00,-1.60 961.17,-1.60"/>
    </edge>
    <edge id="mw_acc" from="n1" to="n2" priority="10">
        <lane id="mw_acc_0" index="0" speed="33.33" length="331.43" acceleration="1" shape="964.57,-11.20 1296.00,-11.20"/>
        <lane id="mw_acc_1" index="1" speed="33.33" length="331.43" shape="964.57,-8.00 1296.00,-8.00"/>
        <lane id="mw_acc_2" index="2" speed="33.33" length="331.43" shape="964.57,-4.80 1296.00,-4.80"/>
        <lane id="mw_acc_3" index="3" speed="33.33" length="331.43" shape="964.57,-1.60 1296.00,-1.60"/>
    </edge>
    <edge id="mw_b" from="n2" to="n3" priority="10">
        <lane id="mw_b_0" index="0" speed="33.33" length="716.48" shape="1304.00,-8.00 2020.48,-8.00"/>
        <lane id="mw_b_1" index="1" speed="33.33" length="716.48" shape="1304.00,-4.80 2020.48,-4.80"/>
        <lane id="mw_b_2" index="2" speed="33.33" length="716.48" shape="1304.00,-1.60 2020.48,-1.60"/>
    </edge>
    <edge id="mw_c" from="n3" to="n4" priority="10">
        <lane id="mw_c_0" index="0" speed="33.33" length="554.67" shape="2041.33,-8.00 2596.00,-8.00"/>
        <lane id="mw_c_1" index="1" speed="33.33" length="554.67" shape="2041.33,-4.80 2596.00,-4.80"/>
        <lane id="mw_c_2" index="2" speed="33.33" length="554.67" shape="2041.33,-1.60 2596.00,-1.60"/>
    </edge>
    <edge id="mw_d" from="n4" to="n5" priority="10">
        <lane id="mw_d_0" index="0" speed="27.78" length="567.11" shape="2604.00,-4.80 3171.11,-4.80"/>
        <lane id="mw_d_1" index="1" speed="27.78" length="567.11" shape="2604.00,-1.60 3171.11,-1.60"/>
    </edge>
    <edge id="mw_e" from="n5" to="n6" priority="10">
        <lane id="mw_e_0" index="0" speed="27.78" length="508.04" shape="3191.96,-4.80 3700.00,-4.80"/>
        <lane id="mw_e_1" index="1" speed="27.78" length="508.04" shape="3191.96,-1.60 3700.00,-1.60"/>
    </edge>
    <edge id="ramp_off" from="n3" to="r1" priority="5">
        <lane id="ramp_off_0" index="0" speed="22.22" length="318.84" shape="2040.81,-12.15 2349.60,-91.55"/>
    </edge>
    <edge id="ramp_on" from="r0" to="n1" priority="5">
        <lane id="ramp_on_0" index="0" speed="22.22" length="320.93" shape="650.40,-91.55 961.22,-11.62"/>
    </edge>

    <junction id="n0" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>
    <junction id="n1" type="priority" x="1000.00" y="0.00" incLanes="ramp_on_0 mw_a_0 mw_a_1 mw_a_2" intLanes=":n1_0_0 :n1_1_0 :n1_1_1 :n1_1_2" shape="964.57,0.00 964.57,-12.80 963.46,-12.81 963.08,-12.85 962.69,-12.91 962.23,-13.02 961.62,-13.17 960.82,-10.07 961.17,-9.60 961.17,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n2" type="priority" x="1300.00" y="0.00" incLanes="mw_acc_0 mw_acc_1 mw_acc_2 mw_acc_3" intLanes=":n2_0_0 :n2_0_1 :n2_0_2" shape="1304.00,0.00 1304.00,-9.60 1300.97,-10.43 1299.03,-11.97 1297.79,-12.56 1296.00,-12.80 1296.00,0.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n3" type="priority" x="2000.00" y="0.00" incLanes="mw_b_0 mw_b_1 mw_b_2" intLanes=":n3_0_0 :n3_1_0 :n3_1_1 :n3_1_2" shape="2041.33,0.00 2041.33,-9.60 2041.21,-10.60 2040.41,-13.70 2036.22,-12.51 2033.13,-11.51 2030.57,-10.70 2027.98,-10.10 2024.81,-9.73 2020.48,-9.60 2020.48,0.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n4" type="priority" x="2600.00" y="0.00" incLanes="mw_c_0 mw_c_1 mw_c_2" intLanes=":n4_0_0 :n4_0_1" shape="2604.00,0.00 2604.00,-6.40 2600.97,-7.23 2599.03,-8.77 2597.79,-9.36 2596.00,-9.60 2596.00,0.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="n5" type="zipper" x="3200.00" y="0.00" incLanes="link_in_0 mw_d_0 mw_d_1" intLanes=":n5_0_0 :n5_1_0 :n5_1_1" shape="3191.96,0.00 3191.96,-6.40 3187.64,-6.53 3184.46,-6.90 3181.88,-7.50 3179.32,-8.31 3176.22,-9.31 3172.03,-10.50 3171.24,-7.40 3171.11,-6.40 3171.11,0.00">
        <request index="0" response="010" foes="010" cont="0"/>
        <request index="1" response="001" foes="001" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="n6" type="dead_end" x="3700.00" y="0.00" incLanes="mw_e_0 mw_e_1" intLanes="" shape="3700.00,-6.40 3700.00,0.00"/>
    <junction id="r0" type="dead_end" x="650.00" y="-90.00" incLanes="" intLanes="" shape="650.00,-90.00 650.80,-93.10"/>
    <junction id="r1" type="dead_end" x="2350.00" y="-90.00" incLanes="ramp_off_0" intLanes="" shape="2349.20,-93.10 2350.00,-90.00"/>
    <junction id="z0" type="dead_end" x="2850.00" y="-90.00" incLanes="" intLanes="" shape="2850.00,-90.00 2850.80,-93.10"/>

    <connection from="link_in" to="mw_e" fromLane="0" toLane="0" via=":n5_0_0" dir="s" state="Z"/>
    <connection from="mw_a" to="mw_acc" fromLane="0" toLane="1" via=":n1_1_0" dir="s" state="M"/>
    <connection from="mw_a" to="mw_acc" fromLane="1" toLane="2" via=":n1_1_1" dir="s" state="M"/>
    <connection from="mw_a" to="mw_acc" fromLane="2" toLane="3" via=":n1_1_2" dir="s" state="M"/>
    <connection from="mw_acc" to="mw_b" fromLane="1" toLane="0" via=":n2_0_0" dir="s" state="M"/>
    <connection from="mw_acc" to="mw_b" fromLane="2" toLane="1" via=":n2_0_1" dir="s" state="M"/>
    <connection from="mw_acc" to="mw_b" fromLane="3" toLane="2" via=":n2_0_2" dir="s" state="M"/>
    <connection from="mw_b" to="ramp_off" fromLane="0" toLane="0" via=":n3_0_0" dir="R" state="M"/>
    <connection from="mw_b" to="mw_c" fromLane="0" toLane="0" via=":n3_1_0" dir="s" state="M"/>
    <connection from="mw_b" to="mw_c" fromLane="1" toLane="1" via=":n3_1_1" dir="s" state="M"/>
    <connection from="mw_b" to="mw_c" fromLane="2" toLane="2" via=":n3_1_2" dir="s" state="M"/>
    <connection from="mw_c" to="mw_d" fromLane="1" toLane="0" via=":n4_0_0" dir="s" state="M"/>
    <connection from="mw_c" to="mw_d" fromLane="2" toLane="1" via=":n4_0_1" dir="s" state="M"/>
    <connection from="mw_d" to="mw_e" fromLane="0" toLane="0" via=":n5_1_0" dir="s" state="Z"/>
    <connection from="mw_d" to="mw_e" fromLane="1" toLane="1" via=":n5_1_1" dir="s" state="M"/>
    <connection from="ramp_on" to="mw_acc" fromLane="0" toLane="0" via=":n1_0_0" dir="s" state="M"/>

    <connection from=":n1_0" to="mw_acc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_1" to="mw_acc" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1" to="mw_acc" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":n1_1" to="mw_acc" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":n2_0" to="mw_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_0" to="mw_b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n2_0" to="mw_b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n3_0" to="ramp_off" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":n3_1" to="mw_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n3_1" to="mw_c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n3_1" to="mw_c" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n4_0" to="mw_d" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n4_0" to="mw_d" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":n5_0" to="mw_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_1" to="mw_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n5_1" to="mw_e" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
