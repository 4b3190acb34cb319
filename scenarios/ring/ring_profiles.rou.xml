<?xml version="1.0" encoding="UTF-8"?>
<!-- 22 vehicles on the 230 m ring, driver profiles cautious / normal / aggressive drawn 1/3 each from vTypeDistribution 'profiles'. Loop 230.04 m, spacing 10.456 m. Written by tools/build_scenarios.py. -->
<routes>
    <vTypeDistribution id="profiles">
        <vType id="kidl_cautious" vClass="passenger" length="5" minGap="2" maxSpeed="30" accel="2.6" decel="4.5" emergencyDecel="9" carFollowModel="IDM" tau="1.5" delta="4" speedFactor="1" speedDev="0" color="0,0.8,0" probability="0.333333">
            <param key="kidl.model" value="kidl-cautious"/>
        </vType>
        <vType id="kidl_normal" vClass="passenger" length="5" minGap="2" maxSpeed="30" accel="2.6" decel="4.5" emergencyDecel="9" carFollowModel="IDM" tau="1.5" delta="4" speedFactor="1" speedDev="0" color="1,0,0" probability="0.333333">
            <param key="kidl.model" value="kidl"/>
        </vType>
        <vType id="kidl_aggressive" vClass="passenger" length="5" minGap="2" maxSpeed="30" accel="2.6" decel="4.5" emergencyDecel="9" carFollowModel="IDM" tau="1.5" delta="4" speedFactor="1" speedDev="0" color="1,0,1" probability="0.333333">
            <param key="kidl.model" value="kidl-aggressive"/>
        </vType>
    </vTypeDistribution>
    <route id="loop" edges="ring_230_0 ring_230_1 ring_230_2 ring_230_3 ring_230_4 ring_230_5 ring_230_6 ring_230_7" repeat="5000"/>
    <vehicle id="v00" type="profiles" route="loop" depart="0" departEdge="0" departPos="0.000" departSpeed="0" departLane="0"/>
    <vehicle id="v01" type="profiles" route="loop" depart="0" departEdge="0" departPos="10.456" departSpeed="0" departLane="0"/>
    <vehicle id="v02" type="profiles" route="loop" depart="0" departEdge="0" departPos="20.913" departSpeed="0" departLane="0"/>
    <vehicle id="v03" type="profiles" route="loop" depart="0" departEdge="1" departPos="2.609" departSpeed="0" departLane="0"/>
    <vehicle id="v04" type="profiles" route="loop" depart="0" departEdge="1" departPos="13.065" departSpeed="0" departLane="0"/>
    <vehicle id="v05" type="profiles" route="loop" depart="0" departEdge="1" departPos="23.522" departSpeed="0" departLane="0"/>
    <vehicle id="v06" type="profiles" route="loop" depart="0" departEdge="2" departPos="5.228" departSpeed="0" departLane="0"/>
    <vehicle id="v07" type="profiles" route="loop" depart="0" departEdge="2" departPos="15.685" departSpeed="0" departLane="0"/>
    <vehicle id="v08" type="profiles" route="loop" depart="0" departEdge="2" departPos="26.141" departSpeed="0" departLane="0"/>
    <vehicle id="v09" type="profiles" route="loop" depart="0" departEdge="3" departPos="7.837" departSpeed="0" departLane="0"/>
    <vehicle id="v10" type="profiles" route="loop" depart="0" departEdge="3" departPos="18.294" departSpeed="0" departLane="0"/>
    <vehicle id="v11" type="profiles" route="loop" depart="0" departEdge="4" departPos="0.000" departSpeed="0" departLane="0"/>
    <vehicle id="v12" type="profiles" route="loop" depart="0" departEdge="4" departPos="10.456" departSpeed="0" departLane="0"/>
    <vehicle id="v13" type="profiles" route="loop" depart="0" departEdge="4" departPos="20.913" departSpeed="0" departLane="0"/>
    <vehicle id="v14" type="profiles" route="loop" depart="0" departEdge="5" departPos="2.609" departSpeed="0" departLane="0"/>
    <vehicle id="v15" type="profiles" route="loop" depart="0" departEdge="5" departPos="13.065" departSpeed="0" departLane="0"/>
    <vehicle id="v16" type="profiles" route="loop" depart="0" departEdge="5" departPos="23.522" departSpeed="0" departLane="0"/>
    <vehicle id="v17" type="profiles" route="loop" depart="0" departEdge="6" departPos="5.228" departSpeed="0" departLane="0"/>
    <vehicle id="v18" type="profiles" route="loop" depart="0" departEdge="6" departPos="15.685" departSpeed="0" departLane="0"/>
    <vehicle id="v19" type="profiles" route="loop" depart="0" departEdge="6" departPos="26.141" departSpeed="0" departLane="0"/>
    <vehicle id="v20" type="profiles" route="loop" depart="0" departEdge="7" departPos="7.837" departSpeed="0" departLane="0"/>
    <vehicle id="v21" type="profiles" route="loop" depart="0" departEdge="7" departPos="18.294" departSpeed="0" departLane="0"/>
</routes>
