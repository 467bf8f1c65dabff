<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <parkingArea id="green" lane="10_0" startPos="42.58" endPos="67.58" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="green_poi" type="building" color="0,160,0" x="347.01" y="147.91" width="14" height="14" layer="5"/>
    <parkingArea id="red" lane="103_0" startPos="62.05" endPos="87.05" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="red_poi" type="building" color="220,0,0" x="359.84" y="308.59" width="14" height="14" layer="5"/>
    <parkingArea id="blue" lane="153_0" startPos="178.25" endPos="203.25" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="blue_poi" type="building" color="0,0,220" x="818.54" y="427.95" width="14" height="14" layer="5"/>
    <parkingArea id="yellow" lane="22_0" startPos="34.61" endPos="59.61" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="yellow_poi" type="building" color="230,200,0" x="418.66" y="431.52" width="14" height="14" layer="5"/>
    <parkingArea id="white" lane="33_0" startPos="52.49" endPos="77.49" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="white_poi" type="building" color="255,255,255" x="421.56" y="184.26" width="14" height="14" layer="5"/>
    <parkingArea id="black" lane="9_0" startPos="41.93" endPos="66.93" roadsideCapacity="2" friendlyPos="true"/>
    <poi id="black_poi" type="building" color="20,20,20" x="361.61" y="139.90" width="14" height="14" layer="5"/>
</additional>
