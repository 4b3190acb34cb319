<?xml version="1.0" encoding="UTF-8"?>
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
    <!-- netgenerate grid 5x5, 150 m, attached 100 m, 13.89 m/s; node types and priorities set by tools/build_traffic_scenarios.py -->
    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,800.00,800.00" origBoundary="0.00,0.00,800.00,800.00" projParameter="!"/>
    <node id="A0" x="100.00" y="100.00" type="priority"/>
    <node id="A1" x="100.00" y="250.00" type="priority"/>
    <node id="A2" x="100.00" y="400.00" type="priority"/>
    <node id="A3" x="100.00" y="550.00" type="priority"/>
    <node id="A4" x="100.00" y="700.00" type="priority"/>
    <node id="B0" x="250.00" y="100.00" type="right_before_left"/>
    <node id="B1" x="250.00" y="250.00" type="traffic_light"/>
    <node id="B2" x="250.00" y="400.00" type="traffic_light"/>
    <node id="B3" x="250.00" y="550.00" type="traffic_light"/>
    <node id="B4" x="250.00" y="700.00" type="right_before_left"/>
    <node id="C0" x="400.00" y="100.00" type="right_before_left"/>
    <node id="C1" x="400.00" y="250.00" type="traffic_light"/>
    <node id="C2" x="400.00" y="400.00" type="traffic_light"/>
    <node id="C3" x="400.00" y="550.00" type="traffic_light"/>
    <node id="C4" x="400.00" y="700.00" type="right_before_left"/>
    <node id="D0" x="550.00" y="100.00" type="right_before_left"/>
    <node id="D1" x="550.00" y="250.00" type="traffic_light"/>
    <node id="D2" x="550.00" y="400.00" type="traffic_light"/>
    <node id="D3" x="550.00" y="550.00" type="traffic_light"/>
    <node id="D4" x="550.00" y="700.00" type="right_before_left"/>
    <node id="E0" x="700.00" y="100.00" type="priority"/>
    <node id="E1" x="700.00" y="250.00" type="priority"/>
    <node id="E2" x="700.00" y="400.00" type="priority"/>
    <node id="E3" x="700.00" y="550.00" type="priority"/>
    <node id="E4" x="700.00" y="700.00" type="priority"/>
    <node id="bottom0" x="100.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="bottom1" x="250.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="bottom2" x="400.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="bottom3" x="550.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="bottom4" x="700.00" y="0.00" type="dead_end" fringe="outer"/>
    <node id="left0" x="0.00" y="100.00" type="dead_end" fringe="outer"/>
    <node id="left1" x="0.00" y="250.00" type="dead_end" fringe="outer"/>
    <node id="left2" x="0.00" y="400.00" type="dead_end" fringe="outer"/>
    <node id="left3" x="0.00" y="550.00" type="dead_end" fringe="outer"/>
    <node id="left4" x="0.00" y="700.00" type="dead_end" fringe="outer"/>
    <node id="right0" x="800.00" y="100.00" type="dead_end" fringe="outer"/>
    <node id="right1" x="800.00" y="250.00" type="dead_end" fringe="outer"/>
    <node id="right2" x="800.00" y="400.00" type="dead_end" fringe="outer"/>
    <node id="right3" x="800.00" y="550.00" type="dead_end" fringe="outer"/>
    <node id="right4" x="800.00" y="700.00" type="dead_end" fringe="outer"/>
    <node id="top0" x="100.00" y="800.00" type="dead_end" fringe="outer"/>
    <node id="top1" x="250.00" y="800.00" type="dead_end" fringe="outer"/>
    <node id="top2" x="400.00" y="800.00" type="dead_end" fringe="outer"/>
    <node id="top3" x="550.00" y="800.00" type="dead_end" fringe="outer"/>
    <node id="top4" x="700.00" y="800.00" type="dead_end" fringe="outer"/>
</nodes>
