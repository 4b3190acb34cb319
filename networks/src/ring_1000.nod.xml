<?xml version="1.0" encoding="UTF-8"?>
<!-- Single-lane ring, 8 arc edges, radius 157.5727 m. Written by tools/build_networks.py. -->
<nodes>
    <node id="n0" x="157.573" y="0.000" type="priority"/>
    <node id="n1" x="111.421" y="111.421" type="priority"/>
    <node id="n2" x="0.000" y="157.573" type="priority"/>
    <node id="n3" x="-111.421" y="111.421" type="priority"/>
    <node id="n4" x="-157.573" y="0.000" type="priority"/>
    <node id="n5" x="-111.421" y="-111.421" type="priority"/>
    <node id="n6" x="-0.000" y="-157.573" type="priority"/>
    <node id="n7" x="111.421" y="-111.421" type="priority"/>
</nodes>
