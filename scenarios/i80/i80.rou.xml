<?xml version="1.0" encoding="UTF-8"?>
<!-- I-80 Emeryville approximation, congested demand: 5 general lanes x 1650 veh/h, HOV lane 1100 veh/h, Powell St on-ramp 800 veh/h (total 10150 veh/h). KIDL share = probability of the kidl types in each vTypeDistribution. Written by tools/build_scenarios.py. -->
<routes>
    <vTypeDistribution id="mix">
        <vType id="kidl" vClass="passenger" length="5" minGap="2" maxSpeed="30" accel="2.6" decel="4.5" emergencyDecel="9" carFollowModel="Krauss" sigma="0" tau="1" speedFactor="1" speedDev="0" color="1,0,0" probability="0.25">
            <param key="kidl.model" value="default"/>
        </vType>
        <vType id="idm" vClass="passenger" length="5" minGap="2" maxSpeed="30" accel="1" decel="1.5" emergencyDecel="9" carFollowModel="IDM" tau="1.5" delta="4" speedFactor="1" speedDev="0.1" color="0,0.4,1" probability="0.75"/>
    </vTypeDistribution>
    <vTypeDistribution id="mix_hov">
        <vType id="kidl_hov" vClass="hov" length="5" minGap="2" maxSpeed="30" accel="2.6" decel="4.5" emergencyDecel="9" carFollowModel="Krauss" sigma="0" tau="1" speedFactor="1" speedDev="0" color="1,0,0" probability="0.25">
            <param key="kidl.model" value="default"/>
        </vType>
        <vType id="idm_hov" vClass="hov" length="5" minGap="2" maxSpeed="30" accel="1" decel="1.5" emergencyDecel="9" carFollowModel="IDM" tau="1.5" delta="4" speedFactor="1" speedDev="0.1" color="0,0.4,1" probability="0.75"/>
    </vTypeDistribution>
    <route id="main" edges="i80_up i80_merge i80_main i80_down"/>
    <route id="ramp" edges="powell_on i80_merge i80_main i80_down"/>
    <flow id="main_0" type="mix" route="main" begin="0" end="3600" vehsPerHour="1650" departLane="0" departSpeed="max" departPos="free"/>
    <flow id="main_1" type="mix" route="main" begin="0" end="3600" vehsPerHour="1650" departLane="1" departSpeed="max" departPos="free"/>
    <flow id="main_2" type="mix" route="main" begin="0" end="3600" vehsPerHour="1650" departLane="2" departSpeed="max" departPos="free"/>
    <flow id="main_3" type="mix" route="main" begin="0" end="3600" vehsPerHour="1650" departLane="3" departSpeed="max" departPos="free"/>
    <flow id="main_4" type="mix" route="main" begin="0" end="3600" vehsPerHour="1650" departLane="4" departSpeed="max" departPos="free"/>
    <flow id="hov" type="mix_hov" route="main" begin="0" end="3600" vehsPerHour="1100" departLane="5" departSpeed="max" departPos="free"/>
    <flow id="powell" type="mix" route="ramp" begin="0" end="3600" vehsPerHour="800" departLane="0" departSpeed="max" departPos="base"/>
</routes>
