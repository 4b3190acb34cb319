<?xml version="1.0" encoding="UTF-8"?>
<!-- US-101 Hollywood Fwy approximation, congested demand: 5 lanes x 1750 veh/h, Ventura on-ramp 1300 veh/h, 15% of each leaving at the Cahuenga off-ramp. KIDL share = probability of the kidl types in the vTypeDistribution. Written by tools/build_scenarios.py. -->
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
    <route id="through" edges="us101_up us101_s1 us101_aux us101_s3 us101_down"/>
    <route id="exit" edges="us101_up us101_s1 us101_aux cahuenga_off"/>
    <route id="ramp_through" edges="ventura_on us101_aux us101_s3 us101_down"/>
    <route id="ramp_exit" edges="ventura_on us101_aux cahuenga_off"/>
    <flow id="through_0" type="mix" route="through" begin="0" end="3600" vehsPerHour="1487.5" departLane="0" departSpeed="max" departPos="free"/>
    <flow id="through_1" type="mix" route="through" begin="0" end="3600" vehsPerHour="1487.5" departLane="1" departSpeed="max" departPos="free"/>
    <flow id="through_2" type="mix" route="through" begin="0" end="3600" vehsPerHour="1487.5" departLane="2" departSpeed="max" departPos="free"/>
    <flow id="through_3" type="mix" route="through" begin="0" end="3600" vehsPerHour="1487.5" departLane="3" departSpeed="max" departPos="free"/>
    <flow id="through_4" type="mix" route="through" begin="0" end="3600" vehsPerHour="1487.5" departLane="4" departSpeed="max" departPos="free"/>
    <flow id="exit_0" type="mix" route="exit" begin="0" end="3600" vehsPerHour="656.25" departLane="0" departSpeed="max" departPos="free"/>
    <flow id="exit_1" type="mix" route="exit" begin="0" end="3600" vehsPerHour="656.25" departLane="1" departSpeed="max" departPos="free"/>
    <flow id="ventura_through" type="mix" route="ramp_through" begin="0" end="3600" vehsPerHour="1105" departLane="0" departSpeed="max" departPos="base"/>
    <flow id="ventura_exit" type="mix" route="ramp_exit" begin="0" end="3600" vehsPerHour="195" departLane="0" departSpeed="max" departPos="base"/>
</routes>
