<routes>
<vType id="kidl" length="5.0" minGap="2.0" maxSpeed="60" accel="5" decel="5" emergencyDecel="9" speedDev="0" carFollowModel="IDM"><param key="kidl.model" value="/work/wt-train/models/kidl.pt"/></vType>
<route id="loop" edges="ring_230_0 ring_230_1 ring_230_2 ring_230_3 ring_230_4 ring_230_5 ring_230_6 ring_230_7" repeat="10000"/>
<vehicle id="r00" type="kidl" route="loop" depart="0" departEdge="0" departPos="1.000" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r01" type="kidl" route="loop" depart="0" departEdge="0" departPos="10.418" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r02" type="kidl" route="loop" depart="0" departEdge="0" departPos="20.836" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r03" type="kidl" route="loop" depart="0" departEdge="1" departPos="2.605" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r04" type="kidl" route="loop" depart="0" departEdge="1" departPos="13.023" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r05" type="kidl" route="loop" depart="0" departEdge="1" departPos="23.441" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r06" type="kidl" route="loop" depart="0" departEdge="2" departPos="5.209" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r07" type="kidl" route="loop" depart="0" departEdge="2" departPos="15.627" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r08" type="kidl" route="loop" depart="0" departEdge="2" departPos="26.045" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r09" type="kidl" route="loop" depart="0" departEdge="3" departPos="7.814" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r10" type="kidl" route="loop" depart="0" departEdge="3" departPos="18.232" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r11" type="kidl" route="loop" depart="0" departEdge="4" departPos="0.000" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r12" type="kidl" route="loop" depart="0" departEdge="4" departPos="10.418" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r13" type="kidl" route="loop" depart="0" departEdge="4" departPos="20.836" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r14" type="kidl" route="loop" depart="0" departEdge="5" departPos="2.605" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r15" type="kidl" route="loop" depart="0" departEdge="5" departPos="13.023" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r16" type="kidl" route="loop" depart="0" departEdge="5" departPos="23.441" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r17" type="kidl" route="loop" depart="0" departEdge="6" departPos="5.209" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r18" type="kidl" route="loop" depart="0" departEdge="6" departPos="15.627" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r19" type="kidl" route="loop" depart="0" departEdge="6" departPos="26.045" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r20" type="kidl" route="loop" depart="0" departEdge="7" departPos="7.814" departSpeed="4.3000" insertionChecks="none"/>
<vehicle id="r21" type="kidl" route="loop" depart="0" departEdge="7" departPos="18.232" departSpeed="4.3000" insertionChecks="none"/>
</routes>
