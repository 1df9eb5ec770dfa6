<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 15:24:09.591146 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/root/.cache/detrive/sumo/grid4-57aa82bc1b0e.net.xml"/>
    <output-trip-file value="/tmp/detrive-sumo-1ahw80mp/trips.xml"/>
    <trip-attributes value="departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <fringe-factor value="5"/>
    <seed value="500"/>
    <min-distance value="120.0"/>
    <period value="1.429"/>
</configuration>
-->

<!-- generated on 2026-12-13T15:24:09.449480+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/root/.cache/detrive/sumo/grid4-57aa82bc1b0e.net.xml"/>
        <route-files value="/tmp/detrive-sumo-1ahw80mp/trips.xml"/>
    </input>

    <output>
        <output-file value="routes.rou.xml"/>
        <alternatives-output value="NUL"/>
    </output>

    <report>
        <no-warnings value="true"/>
        <ignore-errors value="true"/>
        <no-step-log value="true"/>
    </report>

</duarouterConfiguration>
-->

<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="0" depart="0.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1" depart="1.43" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2" depart="2.86" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="3" depart="4.29" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="4" depart="5.72" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="5" depart="7.15" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="6" depart="8.57" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="7" depart="10.00" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="8" depart="11.43" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="9" depart="12.86" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="10" depart="14.29" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="11" depart="15.72" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="12" depart="17.15" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="13" depart="18.58" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1"/>
    </vehicle>
    <vehicle id="14" depart="20.01" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="15" depart="21.43" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="16" depart="22.86" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="17" depart="24.29" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="18" depart="25.72" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="19" depart="27.15" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="20" depart="28.58" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="21" depart="30.01" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="22" depart="31.44" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="23" depart="32.87" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="24" depart="34.30" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="25" depart="35.72" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="26" depart="37.15" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="27" depart="38.58" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="28" depart="40.01" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="29" depart="41.44" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2"/>
    </vehicle>
    <vehicle id="30" depart="42.87" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="31" depart="44.30" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="32" depart="45.73" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2"/>
    </vehicle>
    <vehicle id="33" depart="47.16" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="34" depart="48.59" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="35" depart="50.02" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="36" depart="51.44" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="37" depart="52.87" departLane="best" departSpeed="max">
        <route edges="A0A1 A1left1"/>
    </vehicle>
    <vehicle id="38" depart="54.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="39" depart="55.73" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="40" depart="57.16" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="41" depart="58.59" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="42" depart="60.02" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="43" depart="61.45" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="44" depart="62.88" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="45" depart="64.31" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="46" depart="65.73" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="47" depart="67.16" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="48" depart="68.59" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="49" depart="70.02" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="50" depart="71.45" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="51" depart="72.88" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="52" depart="74.31" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="53" depart="75.74" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="54" depart="77.17" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="55" depart="78.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="56" depart="80.02" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="57" depart="81.45" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="58" depart="82.88" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="59" depart="84.31" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="60" depart="85.74" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="61" depart="87.17" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="62" depart="88.60" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="63" depart="90.03" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="64" depart="91.46" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="65" depart="92.89" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="66" depart="94.31" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="67" depart="95.74" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="68" depart="97.17" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="69" depart="98.60" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="70" depart="100.03" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="71" depart="101.46" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="72" depart="102.89" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="73" depart="104.32" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="74" depart="105.75" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="75" depart="107.18" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="76" depart="108.60" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="77" depart="110.03" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="78" depart="111.46" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="79" depart="112.89" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="80" depart="114.32" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="81" depart="115.75" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="82" depart="117.18" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="83" depart="118.61" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="84" depart="120.04" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="85" depart="121.47" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="86" depart="122.89" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="87" depart="124.32" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="88" depart="125.75" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="89" depart="127.18" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="90" depart="128.61" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="91" depart="130.04" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="92" depart="131.47" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="93" depart="132.90" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="94" depart="134.33" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="95" depart="135.76" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="96" depart="137.18" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="97" depart="138.61" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="98" depart="140.04" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="99" depart="141.47" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="100" depart="142.90" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="101" depart="144.33" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1"/>
    </vehicle>
    <vehicle id="102" depart="145.76" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="103" depart="147.19" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="104" depart="148.62" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="105" depart="150.05" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="106" depart="151.47" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="107" depart="152.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="108" depart="154.33" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="109" depart="155.76" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="110" depart="157.19" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0"/>
    </vehicle>
    <vehicle id="111" depart="158.62" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="112" depart="160.05" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="113" depart="161.48" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2"/>
    </vehicle>
    <vehicle id="114" depart="162.91" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="115" depart="164.34" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="116" depart="165.76" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="117" depart="167.19" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0"/>
    </vehicle>
    <vehicle id="118" depart="168.62" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="119" depart="170.05" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="120" depart="171.48" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="121" depart="172.91" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="122" depart="174.34" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="123" depart="175.77" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="124" depart="177.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="125" depart="178.63" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="126" depart="180.05" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="127" depart="181.48" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="128" depart="182.91" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2"/>
    </vehicle>
    <vehicle id="129" depart="184.34" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="130" depart="185.77" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="131" depart="187.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="132" depart="188.63" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="133" depart="190.06" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="134" depart="191.49" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="135" depart="192.92" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="136" depart="194.34" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="137" depart="195.77" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="138" depart="197.20" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="139" depart="198.63" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="140" depart="200.06" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="141" depart="201.49" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="142" depart="202.92" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="143" depart="204.35" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="144" depart="205.78" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="145" depart="207.21" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="146" depart="208.63" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="147" depart="210.06" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="148" depart="211.49" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="149" depart="212.92" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="150" depart="214.35" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="151" depart="215.78" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="152" depart="217.21" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="153" depart="218.64" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="154" depart="220.07" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="155" depart="221.50" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="156" depart="222.92" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="157" depart="224.35" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="158" depart="225.78" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="159" depart="227.21" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="160" depart="228.64" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="161" depart="230.07" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="162" depart="231.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="163" depart="232.93" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="164" depart="234.36" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="165" depart="235.79" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="166" depart="237.21" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="167" depart="238.64" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="168" depart="240.07" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="169" depart="241.50" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="170" depart="242.93" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="171" depart="244.36" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="172" depart="245.79" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="173" depart="247.22" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="174" depart="248.65" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="175" depart="250.08" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="176" depart="251.50" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="177" depart="252.93" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="178" depart="254.36" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="179" depart="255.79" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="180" depart="257.22" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="181" depart="258.65" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="182" depart="260.08" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="183" depart="261.51" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="184" depart="262.94" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="185" depart="264.37" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="186" depart="265.79" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="187" depart="267.22" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="188" depart="268.65" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="189" depart="270.08" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="190" depart="271.51" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="191" depart="272.94" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="192" depart="274.37" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="193" depart="275.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="194" depart="277.23" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="195" depart="278.65" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="196" depart="280.08" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="197" depart="281.51" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="198" depart="282.94" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="199" depart="284.37" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="200" depart="285.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="201" depart="287.23" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="202" depart="288.66" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="203" depart="290.09" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="204" depart="291.52" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="205" depart="292.94" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="206" depart="294.37" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="207" depart="295.80" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="208" depart="297.23" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="209" depart="298.66" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="210" depart="300.09" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="211" depart="301.52" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="212" depart="302.95" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="213" depart="304.38" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="214" depart="305.81" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="215" depart="307.23" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="216" depart="308.66" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="217" depart="310.09" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="218" depart="311.52" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="219" depart="312.95" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="220" depart="314.38" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="221" depart="315.81" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="222" depart="317.24" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="223" depart="318.67" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="224" depart="320.10" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="225" depart="321.52" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="226" depart="322.95" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="227" depart="324.38" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="228" depart="325.81" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="229" depart="327.24" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="230" depart="328.67" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="231" depart="330.10" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="232" depart="331.53" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="233" depart="332.96" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="234" depart="334.39" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="235" depart="335.81" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="236" depart="337.24" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="237" depart="338.67" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="238" depart="340.10" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="239" depart="341.53" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="240" depart="342.96" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="241" depart="344.39" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="242" depart="345.82" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="243" depart="347.25" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="244" depart="348.68" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="245" depart="350.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="246" depart="351.53" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="247" depart="352.96" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="248" depart="354.39" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="249" depart="355.82" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="250" depart="357.25" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="251" depart="358.68" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="252" depart="360.11" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="253" depart="361.54" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="254" depart="362.97" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="255" depart="364.39" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="256" depart="365.82" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="257" depart="367.25" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="258" depart="368.68" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="259" depart="370.11" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="260" depart="371.54" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="261" depart="372.97" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="262" depart="374.40" departLane="best" departSpeed="max">
        <route edges="D1D2 D2right2"/>
    </vehicle>
    <vehicle id="263" depart="375.83" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="264" depart="377.26" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="265" depart="378.68" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="266" depart="380.11" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="267" depart="381.54" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="268" depart="382.97" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="269" depart="384.40" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="270" depart="385.83" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="271" depart="387.26" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="272" depart="388.69" departLane="best" departSpeed="max">
        <route edges="A2A3 A3top0"/>
    </vehicle>
    <vehicle id="273" depart="390.12" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="274" depart="391.55" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="275" depart="392.97" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="276" depart="394.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="277" depart="395.83" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="278" depart="397.26" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="279" depart="398.69" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="280" depart="400.12" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="281" depart="401.55" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="282" depart="402.98" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="283" depart="404.41" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="284" depart="405.84" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="285" depart="407.26" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="286" depart="408.69" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="287" depart="410.12" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="288" depart="411.55" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="289" depart="412.98" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="290" depart="414.41" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="291" depart="415.84" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="292" depart="417.27" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="293" depart="418.70" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="294" depart="420.13" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="295" depart="421.55" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="296" depart="422.98" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="297" depart="424.41" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="298" depart="425.84" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="299" depart="427.27" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="300" depart="428.70" departLane="best" departSpeed="max">
        <route edges="B3C3 C3top2"/>
    </vehicle>
    <vehicle id="301" depart="430.13" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="302" depart="431.56" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="303" depart="432.99" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="304" depart="434.42" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="305" depart="435.84" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="306" depart="437.27" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="307" depart="438.70" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="308" depart="440.13" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="309" depart="441.56" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="310" depart="442.99" departLane="best" departSpeed="max">
        <route edges="A2A3 A3left3"/>
    </vehicle>
    <vehicle id="311" depart="444.42" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="312" depart="445.85" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="313" depart="447.28" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="314" depart="448.71" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="315" depart="450.13" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="316" depart="451.56" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="317" depart="452.99" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="318" depart="454.42" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="319" depart="455.85" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="320" depart="457.28" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="321" depart="458.71" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="322" depart="460.14" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="323" depart="461.57" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="324" depart="463.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="325" depart="464.42" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0"/>
    </vehicle>
    <vehicle id="326" depart="465.85" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="327" depart="467.28" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="328" depart="468.71" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="329" depart="470.14" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="330" depart="471.57" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="331" depart="473.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="332" depart="474.43" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="333" depart="475.86" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="334" depart="477.29" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="335" depart="478.71" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="336" depart="480.14" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="337" depart="481.57" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="338" depart="483.00" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="339" depart="484.43" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="340" depart="485.86" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="341" depart="487.29" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="342" depart="488.72" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="343" depart="490.15" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="344" depart="491.58" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="345" depart="493.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="346" depart="494.43" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="347" depart="495.86" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="348" depart="497.29" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="349" depart="498.72" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="350" depart="500.15" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="351" depart="501.58" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="352" depart="503.01" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="353" depart="504.44" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="354" depart="505.87" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="355" depart="507.29" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="356" depart="508.72" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="357" depart="510.15" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="358" depart="511.58" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="359" depart="513.01" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="360" depart="514.44" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="361" depart="515.87" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="362" depart="517.30" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="363" depart="518.73" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="364" depart="520.16" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="365" depart="521.58" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="366" depart="523.01" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="367" depart="524.44" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="368" depart="525.87" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="369" depart="527.30" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="370" depart="528.73" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="371" depart="530.16" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="372" depart="531.59" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="373" depart="533.02" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="374" depart="534.45" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="375" depart="535.87" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="376" depart="537.30" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="377" depart="538.73" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0"/>
    </vehicle>
    <vehicle id="378" depart="540.16" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="379" depart="541.59" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="380" depart="543.02" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="381" depart="544.45" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="382" depart="545.88" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="383" depart="547.31" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="384" depart="548.74" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="385" depart="550.16" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="386" depart="551.59" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="387" depart="553.02" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="388" depart="554.45" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="389" depart="555.88" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="390" depart="557.31" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="391" depart="558.74" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="392" depart="560.17" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="393" depart="561.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="394" depart="563.03" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="395" depart="564.45" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="396" depart="565.88" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="397" depart="567.31" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="398" depart="568.74" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="399" depart="570.17" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="400" depart="571.60" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="401" depart="573.03" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="402" depart="574.46" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="403" depart="575.89" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="404" depart="577.32" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="405" depart="578.74" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="406" depart="580.17" departLane="best" departSpeed="max">
        <route edges="A1A2 A2left2"/>
    </vehicle>
    <vehicle id="407" depart="581.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="408" depart="583.03" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1"/>
    </vehicle>
    <vehicle id="409" depart="584.46" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="410" depart="585.89" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="411" depart="587.32" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="412" depart="588.75" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="413" depart="590.18" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="414" depart="591.61" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="415" depart="593.03" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="416" depart="594.46" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="417" depart="595.89" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="418" depart="597.32" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="419" depart="598.75" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="420" depart="600.18" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="421" depart="601.61" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="422" depart="603.04" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="423" depart="604.47" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="424" depart="605.90" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="425" depart="607.32" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="426" depart="608.75" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="427" depart="610.18" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="428" depart="611.61" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="429" depart="613.04" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="430" depart="614.47" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="431" depart="615.90" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="432" depart="617.33" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="433" depart="618.76" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="434" depart="620.19" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="435" depart="621.61" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="436" depart="623.04" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="437" depart="624.47" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="438" depart="625.90" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="439" depart="627.33" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="440" depart="628.76" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="441" depart="630.19" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="442" depart="631.62" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="443" depart="633.05" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="444" depart="634.48" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="445" depart="635.90" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="446" depart="637.33" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="447" depart="638.76" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="448" depart="640.19" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="449" depart="641.62" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="450" depart="643.05" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="451" depart="644.48" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="452" depart="645.91" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="453" depart="647.34" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="454" depart="648.77" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="455" depart="650.19" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="456" depart="651.62" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="457" depart="653.05" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="458" depart="654.48" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="459" depart="655.91" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="460" depart="657.34" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="461" depart="658.77" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="462" depart="660.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="463" depart="661.63" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="464" depart="663.06" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="465" depart="664.48" departLane="best" departSpeed="max">
        <route edges="D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="466" depart="665.91" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="467" depart="667.34" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="468" depart="668.77" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="469" depart="670.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="470" depart="671.63" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="471" depart="673.06" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="472" depart="674.49" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="473" depart="675.92" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="474" depart="677.35" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2"/>
    </vehicle>
    <vehicle id="475" depart="678.77" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="476" depart="680.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3C2 C2D2"/>
    </vehicle>
    <vehicle id="477" depart="681.63" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="478" depart="683.06" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="479" depart="684.49" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3"/>
    </vehicle>
    <vehicle id="480" depart="685.92" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="481" depart="687.35" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="482" depart="688.78" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="483" depart="690.21" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="484" depart="691.64" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="485" depart="693.06" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="486" depart="694.49" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="487" depart="695.92" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="488" depart="697.35" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="489" depart="698.78" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="490" depart="700.21" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="491" depart="701.64" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="492" depart="703.07" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="493" depart="704.50" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="494" depart="705.93" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="495" depart="707.35" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="496" depart="708.78" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="497" depart="710.21" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="498" depart="711.64" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="499" depart="713.07" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="500" depart="714.50" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="501" depart="715.93" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="502" depart="717.36" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="503" depart="718.79" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="504" depart="720.22" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="505" depart="721.64" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="506" depart="723.07" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="507" depart="724.50" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="508" depart="725.93" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="509" depart="727.36" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="510" depart="728.79" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="511" depart="730.22" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="512" depart="731.65" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="513" depart="733.08" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="514" depart="734.51" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="515" depart="735.93" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="516" depart="737.36" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="517" depart="738.79" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="518" depart="740.22" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="519" depart="741.65" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="520" depart="743.08" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="521" depart="744.51" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="522" depart="745.94" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="523" depart="747.37" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="524" depart="748.80" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="525" depart="750.22" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="526" depart="751.65" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="527" depart="753.08" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="528" depart="754.51" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="529" depart="755.94" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="530" depart="757.37" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="531" depart="758.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="532" depart="760.23" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="533" depart="761.66" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="534" depart="763.09" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="535" depart="764.51" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="536" depart="765.94" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="537" depart="767.37" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="538" depart="768.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="539" depart="770.23" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="540" depart="771.66" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="541" depart="773.09" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="542" depart="774.52" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="543" depart="775.95" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="544" depart="777.38" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="545" depart="778.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="546" depart="780.23" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="547" depart="781.66" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="548" depart="783.09" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3"/>
    </vehicle>
    <vehicle id="549" depart="784.52" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="550" depart="785.95" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="551" depart="787.38" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="552" depart="788.81" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="553" depart="790.24" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="554" depart="791.67" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="555" depart="793.09" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="556" depart="794.52" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="557" depart="795.95" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="558" depart="797.38" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="559" depart="798.81" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="560" depart="800.24" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="561" depart="801.67" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="562" depart="803.10" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="563" depart="804.53" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="564" depart="805.96" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="565" depart="807.38" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="566" depart="808.81" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="567" depart="810.24" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="568" depart="811.67" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="569" depart="813.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="570" depart="814.53" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="571" depart="815.96" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="572" depart="817.39" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="573" depart="818.82" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="574" depart="820.25" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="575" depart="821.67" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="576" depart="823.10" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="577" depart="824.53" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="578" depart="825.96" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="579" depart="827.39" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="580" depart="828.82" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="581" depart="830.25" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="582" depart="831.68" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="583" depart="833.11" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="584" depart="834.54" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="585" depart="835.96" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="586" depart="837.39" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="587" depart="838.82" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="588" depart="840.25" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="589" depart="841.68" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="590" depart="843.11" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="591" depart="844.54" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="592" depart="845.97" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="593" depart="847.40" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="594" depart="848.83" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="595" depart="850.25" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="596" depart="851.68" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="597" depart="853.11" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="598" depart="854.54" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="599" depart="855.97" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="600" depart="857.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="601" depart="858.83" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="602" depart="860.26" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="603" depart="861.69" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="604" depart="863.12" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="605" depart="864.54" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="606" depart="865.97" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="607" depart="867.40" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="608" depart="868.83" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="609" depart="870.26" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="610" depart="871.69" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="611" depart="873.12" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="612" depart="874.55" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="613" depart="875.98" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="614" depart="877.41" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="615" depart="878.83" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="616" depart="880.26" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="617" depart="881.69" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="618" depart="883.12" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="619" depart="884.55" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="620" depart="885.98" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="621" depart="887.41" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="622" depart="888.84" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="623" depart="890.27" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="624" depart="891.70" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="625" depart="893.12" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="626" depart="894.55" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="627" depart="895.98" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="628" depart="897.41" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="629" depart="898.84" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="630" depart="900.27" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="631" depart="901.70" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="632" depart="903.13" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="633" depart="904.56" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="634" depart="905.99" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="635" depart="907.41" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="636" depart="908.84" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="637" depart="910.27" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="638" depart="911.70" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="639" depart="913.13" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="640" depart="914.56" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="641" depart="915.99" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="642" depart="917.42" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="643" depart="918.85" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="644" depart="920.28" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="645" depart="921.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="646" depart="923.13" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="647" depart="924.56" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="648" depart="925.99" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="649" depart="927.42" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="650" depart="928.85" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="651" depart="930.28" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="652" depart="931.71" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="653" depart="933.14" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="654" depart="934.57" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="655" depart="935.99" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="656" depart="937.42" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="657" depart="938.85" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="658" depart="940.28" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="659" depart="941.71" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="660" depart="943.14" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="661" depart="944.57" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="662" depart="946.00" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="663" depart="947.43" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="664" depart="948.86" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="665" depart="950.28" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="666" depart="951.71" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="667" depart="953.14" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2"/>
    </vehicle>
    <vehicle id="668" depart="954.57" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="669" depart="956.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="670" depart="957.43" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="671" depart="958.86" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="672" depart="960.29" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="673" depart="961.72" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="674" depart="963.15" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="675" depart="964.57" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="676" depart="966.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="677" depart="967.43" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="678" depart="968.86" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="679" depart="970.29" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="680" depart="971.72" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="681" depart="973.15" departLane="best" departSpeed="max">
        <route edges="A2A1 A1left1"/>
    </vehicle>
    <vehicle id="682" depart="974.58" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="683" depart="976.01" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="684" depart="977.44" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="685" depart="978.86" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="686" depart="980.29" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="687" depart="981.72" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="688" depart="983.15" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="689" depart="984.58" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="690" depart="986.01" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="691" depart="987.44" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="692" depart="988.87" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="693" depart="990.30" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="694" depart="991.73" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="695" depart="993.15" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="696" depart="994.58" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="697" depart="996.01" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="698" depart="997.44" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="699" depart="998.87" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="700" depart="1000.30" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="701" depart="1001.73" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="702" depart="1003.16" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="703" depart="1004.59" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="704" depart="1006.02" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="705" depart="1007.44" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="706" depart="1008.87" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="707" depart="1010.30" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="708" depart="1011.73" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="709" depart="1013.16" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="710" depart="1014.59" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="711" depart="1016.02" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="712" depart="1017.45" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="713" depart="1018.88" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="714" depart="1020.31" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="715" depart="1021.73" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="716" depart="1023.16" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="717" depart="1024.59" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="718" depart="1026.02" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="719" depart="1027.45" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="720" depart="1028.88" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="721" depart="1030.31" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="722" depart="1031.74" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="723" depart="1033.17" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="724" depart="1034.60" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="725" depart="1036.02" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="726" depart="1037.45" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="727" depart="1038.88" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1"/>
    </vehicle>
    <vehicle id="728" depart="1040.31" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="729" depart="1041.74" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="730" depart="1043.17" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="731" depart="1044.60" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="732" depart="1046.03" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="733" depart="1047.46" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="734" depart="1048.89" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="735" depart="1050.31" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="736" depart="1051.74" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="737" depart="1053.17" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="738" depart="1054.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="739" depart="1056.03" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="740" depart="1057.46" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="741" depart="1058.89" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="742" depart="1060.32" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="743" depart="1061.75" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="744" depart="1063.18" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="745" depart="1064.60" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="746" depart="1066.03" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="747" depart="1067.46" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="748" depart="1068.89" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="749" depart="1070.32" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="750" depart="1071.75" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="751" depart="1073.18" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="752" depart="1074.61" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="753" depart="1076.04" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="754" depart="1077.47" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="755" depart="1078.89" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="756" depart="1080.32" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="757" depart="1081.75" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="758" depart="1083.18" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="759" depart="1084.61" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="760" depart="1086.04" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="761" depart="1087.47" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="762" depart="1088.90" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="763" depart="1090.33" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="764" depart="1091.76" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="765" depart="1093.18" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="766" depart="1094.61" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="767" depart="1096.04" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="768" depart="1097.47" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="769" depart="1098.90" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="770" depart="1100.33" departLane="best" departSpeed="max">
        <route edges="B1B0"/>
    </vehicle>
    <vehicle id="771" depart="1101.76" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="772" depart="1103.19" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="773" depart="1104.62" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="774" depart="1106.05" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="775" depart="1107.47" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="776" depart="1108.90" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="777" depart="1110.33" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="778" depart="1111.76" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="779" depart="1113.19" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="780" depart="1114.62" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="781" depart="1116.05" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="782" depart="1117.48" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="783" depart="1118.91" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2"/>
    </vehicle>
    <vehicle id="784" depart="1120.34" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="785" depart="1121.76" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="786" depart="1123.19" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="787" depart="1124.62" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="788" depart="1126.05" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="789" depart="1127.48" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="790" depart="1128.91" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1"/>
    </vehicle>
    <vehicle id="791" depart="1130.34" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="792" depart="1131.77" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="793" depart="1133.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="794" depart="1134.63" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="795" depart="1136.05" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="796" depart="1137.48" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="797" depart="1138.91" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="798" depart="1140.34" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="799" depart="1141.77" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="800" depart="1143.20" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="801" depart="1144.63" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="802" depart="1146.06" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="803" depart="1147.49" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="804" depart="1148.92" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="805" depart="1150.34" departLane="best" departSpeed="max">
        <route edges="A1A2"/>
    </vehicle>
    <vehicle id="806" depart="1151.77" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="807" depart="1153.20" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="808" depart="1154.63" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="809" depart="1156.06" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="810" depart="1157.49" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="811" depart="1158.92" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="812" depart="1160.35" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="813" depart="1161.78" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="814" depart="1163.21" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="815" depart="1164.63" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="816" depart="1166.06" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="817" depart="1167.49" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="818" depart="1168.92" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="819" depart="1170.35" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="820" depart="1171.78" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="821" depart="1173.21" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="822" depart="1174.64" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="823" depart="1176.07" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="824" depart="1177.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="825" depart="1178.92" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="826" depart="1180.35" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="827" depart="1181.78" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="828" depart="1183.21" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="829" depart="1184.64" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="830" depart="1186.07" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="831" depart="1187.50" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="832" depart="1188.93" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="833" depart="1190.36" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="834" depart="1191.79" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="835" depart="1193.21" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="836" depart="1194.64" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="837" depart="1196.07" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="838" depart="1197.50" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="839" depart="1198.93" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="840" depart="1200.36" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="841" depart="1201.79" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="842" depart="1203.22" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="843" depart="1204.65" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="844" depart="1206.08" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="845" depart="1207.50" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2"/>
    </vehicle>
    <vehicle id="846" depart="1208.93" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="847" depart="1210.36" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="848" depart="1211.79" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="849" depart="1213.22" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="850" depart="1214.65" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="851" depart="1216.08" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="852" depart="1217.51" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="853" depart="1218.94" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="854" depart="1220.37" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="855" depart="1221.79" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="856" depart="1223.22" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="857" depart="1224.65" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="858" depart="1226.08" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="859" depart="1227.51" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="860" depart="1228.94" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="861" depart="1230.37" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="862" depart="1231.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="863" depart="1233.23" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="864" depart="1234.66" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="865" depart="1236.08" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="866" depart="1237.51" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="867" depart="1238.94" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="868" depart="1240.37" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="869" depart="1241.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="870" depart="1243.23" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="871" depart="1244.66" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="872" depart="1246.09" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="873" depart="1247.52" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="874" depart="1248.95" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="875" depart="1250.38" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="876" depart="1251.80" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="877" depart="1253.23" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3"/>
    </vehicle>
    <vehicle id="878" depart="1254.66" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="879" depart="1256.09" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="880" depart="1257.52" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="881" depart="1258.95" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="882" depart="1260.38" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="883" depart="1261.81" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="884" depart="1263.24" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0"/>
    </vehicle>
    <vehicle id="885" depart="1264.67" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="886" depart="1266.09" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="887" depart="1267.52" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="888" depart="1268.95" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="889" depart="1270.38" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="890" depart="1271.81" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="891" depart="1273.24" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="892" depart="1274.67" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="893" depart="1276.10" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="894" depart="1277.53" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="895" depart="1278.96" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="896" depart="1280.38" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="897" depart="1281.81" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="898" depart="1283.24" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="899" depart="1284.67" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="900" depart="1286.10" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="901" depart="1287.53" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="902" depart="1288.96" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="903" depart="1290.39" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="904" depart="1291.82" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="905" depart="1293.25" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="906" depart="1294.67" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="907" depart="1296.10" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="908" depart="1297.53" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="909" depart="1298.96" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="910" depart="1300.39" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="911" depart="1301.82" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="912" depart="1303.25" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="913" depart="1304.68" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="914" depart="1306.11" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="915" depart="1307.54" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="916" depart="1308.96" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="917" depart="1310.39" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="918" depart="1311.82" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="919" depart="1313.25" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="920" depart="1314.68" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="921" depart="1316.11" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="922" depart="1317.54" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="923" depart="1318.97" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="924" depart="1320.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="925" depart="1321.83" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="926" depart="1323.25" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="927" depart="1324.68" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="928" depart="1326.11" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="929" depart="1327.54" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="930" depart="1328.97" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="931" depart="1330.40" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="932" depart="1331.83" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="933" depart="1333.26" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="934" depart="1334.69" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="935" depart="1336.12" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="936" depart="1337.54" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="937" depart="1338.97" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="938" depart="1340.40" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="939" depart="1341.83" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="940" depart="1343.26" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="941" depart="1344.69" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="942" depart="1346.12" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="943" depart="1347.55" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="944" depart="1348.98" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="945" depart="1350.41" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="946" depart="1351.83" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="947" depart="1353.26" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="948" depart="1354.69" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="949" depart="1356.12" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="950" depart="1357.55" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="951" depart="1358.98" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="952" depart="1360.41" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="953" depart="1361.84" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="954" depart="1363.27" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="955" depart="1364.70" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="956" depart="1366.12" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="957" depart="1367.55" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="958" depart="1368.98" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="959" depart="1370.41" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="960" depart="1371.84" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="961" depart="1373.27" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="962" depart="1374.70" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="963" depart="1376.13" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="964" depart="1377.56" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="965" depart="1378.99" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="966" depart="1380.41" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="967" depart="1381.84" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="968" depart="1383.27" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="969" depart="1384.70" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="970" depart="1386.13" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="971" depart="1387.56" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="972" depart="1388.99" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="973" depart="1390.42" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="974" depart="1391.85" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="975" depart="1393.28" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="976" depart="1394.70" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="977" depart="1396.13" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="978" depart="1397.56" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="979" depart="1398.99" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="980" depart="1400.42" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="981" depart="1401.85" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="982" depart="1403.28" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="983" depart="1404.71" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="984" depart="1406.14" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="985" depart="1407.57" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="986" depart="1408.99" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="987" depart="1410.42" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="988" depart="1411.85" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="989" depart="1413.28" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1"/>
    </vehicle>
    <vehicle id="990" depart="1414.71" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="991" depart="1416.14" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="992" depart="1417.57" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="993" depart="1419.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="994" depart="1420.43" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="995" depart="1421.86" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="996" depart="1423.28" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="997" depart="1424.71" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="998" depart="1426.14" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="999" depart="1427.57" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1000" depart="1429.00" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1001" depart="1430.43" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="1002" depart="1431.86" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1003" depart="1433.29" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="1004" depart="1434.72" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1005" depart="1436.15" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1006" depart="1437.57" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1007" depart="1439.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1008" depart="1440.43" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1009" depart="1441.86" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1010" depart="1443.29" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1011" depart="1444.72" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1012" depart="1446.15" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1013" depart="1447.58" departLane="best" departSpeed="max">
        <route edges="C3D3"/>
    </vehicle>
    <vehicle id="1014" depart="1449.01" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1015" depart="1450.44" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1016" depart="1451.86" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1017" depart="1453.29" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1018" depart="1454.72" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1019" depart="1456.15" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="1020" depart="1457.58" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="1021" depart="1459.01" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1022" depart="1460.44" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1023" depart="1461.87" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1024" depart="1463.30" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1025" depart="1464.73" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1026" depart="1466.15" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1027" depart="1467.58" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="1028" depart="1469.01" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="1029" depart="1470.44" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1030" depart="1471.87" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1031" depart="1473.30" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="1032" depart="1474.73" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1033" depart="1476.16" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1034" depart="1477.59" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="1035" depart="1479.02" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1036" depart="1480.44" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1037" depart="1481.87" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1038" depart="1483.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1039" depart="1484.73" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1040" depart="1486.16" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="1041" depart="1487.59" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="1042" depart="1489.02" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1043" depart="1490.45" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1044" depart="1491.88" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1045" depart="1493.31" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1046" depart="1494.73" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1047" depart="1496.16" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="1048" depart="1497.59" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1049" depart="1499.02" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1050" depart="1500.45" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="1051" depart="1501.88" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="1052" depart="1503.31" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1053" depart="1504.74" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="1054" depart="1506.17" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="1055" depart="1507.60" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1056" depart="1509.02" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1057" depart="1510.45" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1058" depart="1511.88" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="1059" depart="1513.31" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1060" depart="1514.74" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1061" depart="1516.17" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1062" depart="1517.60" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1063" depart="1519.03" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1064" depart="1520.46" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="1065" depart="1521.89" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1066" depart="1523.31" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1067" depart="1524.74" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1068" depart="1526.17" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1069" depart="1527.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1070" depart="1529.03" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1071" depart="1530.46" departLane="best" departSpeed="max">
        <route edges="B3C3"/>
    </vehicle>
    <vehicle id="1072" depart="1531.89" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1073" depart="1533.32" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1074" depart="1534.75" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1075" depart="1536.18" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1076" depart="1537.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1077" depart="1539.03" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1078" depart="1540.46" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1079" depart="1541.89" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1080" depart="1543.32" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="1081" depart="1544.75" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1082" depart="1546.18" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1083" depart="1547.61" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1084" depart="1549.04" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1085" depart="1550.47" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1086" depart="1551.89" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="1087" depart="1553.32" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1088" depart="1554.75" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1089" depart="1556.18" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1090" depart="1557.61" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="1091" depart="1559.04" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1092" depart="1560.47" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="1093" depart="1561.90" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1094" depart="1563.33" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="1095" depart="1564.76" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1096" depart="1566.18" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="1097" depart="1567.61" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1098" depart="1569.04" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="1099" depart="1570.47" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="1100" depart="1571.90" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1101" depart="1573.33" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1102" depart="1574.76" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1103" depart="1576.19" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1104" depart="1577.62" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="1105" depart="1579.05" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1106" depart="1580.47" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1107" depart="1581.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1108" depart="1583.33" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0"/>
    </vehicle>
    <vehicle id="1109" depart="1584.76" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="1110" depart="1586.19" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="1111" depart="1587.62" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1112" depart="1589.05" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1113" depart="1590.48" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1114" depart="1591.91" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1115" depart="1593.34" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1116" depart="1594.76" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="1117" depart="1596.19" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="1118" depart="1597.62" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1119" depart="1599.05" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1120" depart="1600.48" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1121" depart="1601.91" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1122" depart="1603.34" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1123" depart="1604.77" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="1124" depart="1606.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1125" depart="1607.63" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="1126" depart="1609.05" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1127" depart="1610.48" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="1128" depart="1611.91" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1129" depart="1613.34" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1130" depart="1614.77" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2"/>
    </vehicle>
    <vehicle id="1131" depart="1616.20" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1132" depart="1617.63" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1133" depart="1619.06" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1134" depart="1620.49" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1135" depart="1621.92" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1136" depart="1623.34" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1137" depart="1624.77" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1138" depart="1626.20" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1139" depart="1627.63" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1140" depart="1629.06" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1141" depart="1630.49" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="1142" depart="1631.92" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1143" depart="1633.35" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="1144" depart="1634.78" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0"/>
    </vehicle>
    <vehicle id="1145" depart="1636.21" departLane="best" departSpeed="max">
        <route edges="C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1146" depart="1637.63" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1147" depart="1639.06" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1148" depart="1640.49" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="1149" depart="1641.92" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1150" depart="1643.35" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1151" depart="1644.78" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1152" depart="1646.21" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1153" depart="1647.64" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1154" depart="1649.07" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1155" depart="1650.50" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="1156" depart="1651.92" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1157" depart="1653.35" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1"/>
    </vehicle>
    <vehicle id="1158" depart="1654.78" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1159" depart="1656.21" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1160" depart="1657.64" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1161" depart="1659.07" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1162" depart="1660.50" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1163" depart="1661.93" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1164" depart="1663.36" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="1165" depart="1664.79" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1166" depart="1666.21" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1167" depart="1667.64" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1168" depart="1669.07" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="1169" depart="1670.50" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1170" depart="1671.93" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1171" depart="1673.36" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1172" depart="1674.79" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1173" depart="1676.22" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1174" depart="1677.65" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1175" depart="1679.08" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1176" depart="1680.50" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="1177" depart="1681.93" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1178" depart="1683.36" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1179" depart="1684.79" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1180" depart="1686.22" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1181" depart="1687.65" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1182" depart="1689.08" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1183" depart="1690.51" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1184" depart="1691.94" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="1185" depart="1693.37" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1186" depart="1694.79" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1187" depart="1696.22" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1188" depart="1697.65" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1189" depart="1699.08" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1190" depart="1700.51" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1191" depart="1701.94" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1192" depart="1703.37" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1193" depart="1704.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="1194" depart="1706.23" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1195" depart="1707.66" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1196" depart="1709.08" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1197" depart="1710.51" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1198" depart="1711.94" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1199" depart="1713.37" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1200" depart="1714.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="1201" depart="1716.23" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1202" depart="1717.66" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1203" depart="1719.09" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1204" depart="1720.52" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="1205" depart="1721.95" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="1206" depart="1723.37" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1207" depart="1724.80" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1208" depart="1726.23" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1209" depart="1727.66" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1210" depart="1729.09" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1211" depart="1730.52" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1212" depart="1731.95" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1213" depart="1733.38" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="1214" depart="1734.81" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1215" depart="1736.24" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1216" depart="1737.66" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="1217" depart="1739.09" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="1218" depart="1740.52" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1219" depart="1741.95" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1220" depart="1743.38" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1221" depart="1744.81" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1222" depart="1746.24" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1223" depart="1747.67" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1224" depart="1749.10" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="1225" depart="1750.53" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1226" depart="1751.95" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1227" depart="1753.38" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1228" depart="1754.81" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1229" depart="1756.24" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1230" depart="1757.67" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1231" depart="1759.10" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1232" depart="1760.53" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0"/>
    </vehicle>
    <vehicle id="1233" depart="1761.96" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1234" depart="1763.39" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1235" depart="1764.82" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="1236" depart="1766.24" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1237" depart="1767.67" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1238" depart="1769.10" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1239" depart="1770.53" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1240" depart="1771.96" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1241" depart="1773.39" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1242" depart="1774.82" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1243" depart="1776.25" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="1244" depart="1777.68" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="1245" depart="1779.11" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1246" depart="1780.53" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="1247" depart="1781.96" departLane="best" departSpeed="max">
        <route edges="B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="1248" depart="1783.39" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="1249" depart="1784.82" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1250" depart="1786.25" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1251" depart="1787.68" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="1252" depart="1789.11" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1253" depart="1790.54" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1254" depart="1791.97" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1255" depart="1793.40" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1256" depart="1794.82" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1257" depart="1796.25" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="1258" depart="1797.68" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1259" depart="1799.11" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1260" depart="1800.54" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1261" depart="1801.97" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1262" depart="1803.40" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1263" depart="1804.83" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1264" depart="1806.26" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="1265" depart="1807.69" departLane="best" departSpeed="max">
        <route edges="B0C0"/>
    </vehicle>
    <vehicle id="1266" depart="1809.11" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1267" depart="1810.54" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="1268" depart="1811.97" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1269" depart="1813.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1270" depart="1814.83" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1271" depart="1816.26" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1272" depart="1817.69" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1273" depart="1819.12" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1274" depart="1820.55" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1275" depart="1821.98" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="1276" depart="1823.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1277" depart="1824.83" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1278" depart="1826.26" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1279" depart="1827.69" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1280" depart="1829.12" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1281" depart="1830.55" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1282" depart="1831.98" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="1283" depart="1833.41" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="1284" depart="1834.84" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1285" depart="1836.27" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1286" depart="1837.69" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="1287" depart="1839.12" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1288" depart="1840.55" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1289" depart="1841.98" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="1290" depart="1843.41" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1291" depart="1844.84" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1292" depart="1846.27" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1293" depart="1847.70" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1294" depart="1849.13" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1295" depart="1850.56" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1296" depart="1851.98" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1297" depart="1853.41" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1298" depart="1854.84" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="1299" depart="1856.27" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1300" depart="1857.70" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1301" depart="1859.13" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1302" depart="1860.56" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3"/>
    </vehicle>
    <vehicle id="1303" depart="1861.99" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1304" depart="1863.42" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="1305" depart="1864.85" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1306" depart="1866.27" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1307" depart="1867.70" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1308" depart="1869.13" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1309" depart="1870.56" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1310" depart="1871.99" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1311" depart="1873.42" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="1312" depart="1874.85" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1313" depart="1876.28" departLane="best" departSpeed="max">
        <route edges="C2D2"/>
    </vehicle>
    <vehicle id="1314" depart="1877.71" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1315" depart="1879.14" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1316" depart="1880.56" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1317" depart="1881.99" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1318" depart="1883.42" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1319" depart="1884.85" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1320" depart="1886.28" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1321" depart="1887.71" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="1322" depart="1889.14" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1323" depart="1890.57" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="1324" depart="1892.00" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1325" depart="1893.43" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3"/>
    </vehicle>
    <vehicle id="1326" depart="1894.85" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="1327" depart="1896.28" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="1328" depart="1897.71" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1329" depart="1899.14" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1330" depart="1900.57" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1331" depart="1902.00" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1332" depart="1903.43" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1333" depart="1904.86" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="1334" depart="1906.29" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1335" depart="1907.72" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1336" depart="1909.14" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0"/>
    </vehicle>
    <vehicle id="1337" depart="1910.57" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1338" depart="1912.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="1339" depart="1913.43" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1340" depart="1914.86" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1341" depart="1916.29" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1342" depart="1917.72" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="1343" depart="1919.15" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1344" depart="1920.58" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1345" depart="1922.01" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1346" depart="1923.43" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1347" depart="1924.86" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1348" depart="1926.29" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1349" depart="1927.72" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1350" depart="1929.15" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1351" depart="1930.58" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1352" depart="1932.01" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1353" depart="1933.44" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1354" depart="1934.87" departLane="best" departSpeed="max">
        <route edges="B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1355" depart="1936.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1356" depart="1937.72" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1357" depart="1939.15" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1358" depart="1940.58" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1359" depart="1942.01" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1360" depart="1943.44" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1361" depart="1944.87" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1362" depart="1946.30" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="1363" depart="1947.73" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1364" depart="1949.16" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="1365" depart="1950.59" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1366" depart="1952.01" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1367" depart="1953.44" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1368" depart="1954.87" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1369" depart="1956.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1370" depart="1957.73" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1371" depart="1959.16" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1372" depart="1960.59" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1373" depart="1962.02" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1374" depart="1963.45" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2"/>
    </vehicle>
    <vehicle id="1375" depart="1964.88" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="1376" depart="1966.30" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1377" depart="1967.73" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1378" depart="1969.16" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1379" depart="1970.59" departLane="best" departSpeed="max">
        <route edges="C3C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1380" depart="1972.02" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1381" depart="1973.45" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1382" depart="1974.88" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1383" depart="1976.31" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1384" depart="1977.74" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="1385" depart="1979.17" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1386" depart="1980.59" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1387" depart="1982.02" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1388" depart="1983.45" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1389" depart="1984.88" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="1390" depart="1986.31" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1391" depart="1987.74" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="1392" depart="1989.17" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1393" depart="1990.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1394" depart="1992.03" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="1395" depart="1993.46" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1396" depart="1994.88" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="1397" depart="1996.31" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1398" depart="1997.74" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1399" depart="1999.17" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1400" depart="2000.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1401" depart="2002.03" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1402" depart="2003.46" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1403" depart="2004.89" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1404" depart="2006.32" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="1405" depart="2007.75" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1406" depart="2009.17" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1407" depart="2010.60" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2"/>
    </vehicle>
    <vehicle id="1408" depart="2012.03" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1409" depart="2013.46" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1410" depart="2014.89" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1411" depart="2016.32" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1412" depart="2017.75" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1413" depart="2019.18" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1414" depart="2020.61" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1415" depart="2022.04" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1416" depart="2023.46" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1417" depart="2024.89" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1418" depart="2026.32" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1419" depart="2027.75" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1420" depart="2029.18" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1421" depart="2030.61" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1422" depart="2032.04" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="1423" depart="2033.47" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3"/>
    </vehicle>
    <vehicle id="1424" depart="2034.90" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="1425" depart="2036.33" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1426" depart="2037.75" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1427" depart="2039.18" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1428" depart="2040.61" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1429" depart="2042.04" departLane="best" departSpeed="max">
        <route edges="C3C2"/>
    </vehicle>
    <vehicle id="1430" depart="2043.47" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1431" depart="2044.90" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1432" depart="2046.33" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1433" depart="2047.76" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1434" depart="2049.19" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="1435" depart="2050.62" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1436" depart="2052.04" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1437" depart="2053.47" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1438" depart="2054.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="1439" depart="2056.33" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="1440" depart="2057.76" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1441" depart="2059.19" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1442" depart="2060.62" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="1443" depart="2062.05" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1444" depart="2063.48" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1445" depart="2064.91" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="1446" depart="2066.33" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1447" depart="2067.76" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1448" depart="2069.19" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="1449" depart="2070.62" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1450" depart="2072.05" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1451" depart="2073.48" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1452" depart="2074.91" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1453" depart="2076.34" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1454" depart="2077.77" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="1455" depart="2079.20" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1456" depart="2080.62" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1457" depart="2082.05" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="1458" depart="2083.48" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="1459" depart="2084.91" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1460" depart="2086.34" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1461" depart="2087.77" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="1462" depart="2089.20" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1463" depart="2090.63" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1464" depart="2092.06" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1465" depart="2093.49" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1466" depart="2094.91" departLane="best" departSpeed="max">
        <route edges="C3B3"/>
    </vehicle>
    <vehicle id="1467" depart="2096.34" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="1468" depart="2097.77" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1469" depart="2099.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1470" depart="2100.63" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1471" depart="2102.06" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="1472" depart="2103.49" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1473" depart="2104.92" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="1474" depart="2106.35" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1475" depart="2107.78" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1476" depart="2109.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="1477" depart="2110.63" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="1478" depart="2112.06" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1479" depart="2113.49" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1480" depart="2114.92" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1481" depart="2116.35" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1482" depart="2117.78" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1483" depart="2119.21" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="1484" depart="2120.64" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1485" depart="2122.07" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1486" depart="2123.49" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="1487" depart="2124.92" departLane="best" departSpeed="max">
        <route edges="D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1488" depart="2126.35" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="1489" depart="2127.78" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="1490" depart="2129.21" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="1491" depart="2130.64" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1492" depart="2132.07" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="1493" depart="2133.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1494" depart="2134.93" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1495" depart="2136.36" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1496" depart="2137.78" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1497" depart="2139.21" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1498" depart="2140.64" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1499" depart="2142.07" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1500" depart="2143.50" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1501" depart="2144.93" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1502" depart="2146.36" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1503" depart="2147.79" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="1504" depart="2149.22" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1505" depart="2150.65" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1506" depart="2152.07" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3"/>
    </vehicle>
    <vehicle id="1507" depart="2153.50" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1508" depart="2154.93" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1509" depart="2156.36" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1510" depart="2157.79" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1511" depart="2159.22" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1512" depart="2160.65" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1513" depart="2162.08" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1514" depart="2163.51" departLane="best" departSpeed="max">
        <route edges="B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1515" depart="2164.94" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1516" depart="2166.36" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1517" depart="2167.79" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="1518" depart="2169.22" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1519" depart="2170.65" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1520" depart="2172.08" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1521" depart="2173.51" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="1522" depart="2174.94" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1523" depart="2176.37" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1524" depart="2177.80" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1525" depart="2179.23" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1526" depart="2180.65" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1527" depart="2182.08" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1528" depart="2183.51" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1529" depart="2184.94" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1530" depart="2186.37" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1531" depart="2187.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1532" depart="2189.23" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1533" depart="2190.66" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1534" depart="2192.09" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1535" depart="2193.52" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1536" depart="2194.94" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1537" depart="2196.37" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1538" depart="2197.80" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1539" depart="2199.23" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1540" depart="2200.66" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="1541" depart="2202.09" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1542" depart="2203.52" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1543" depart="2204.95" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1544" depart="2206.38" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1545" depart="2207.81" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1"/>
    </vehicle>
    <vehicle id="1546" depart="2209.23" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="1547" depart="2210.66" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1548" depart="2212.09" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="1549" depart="2213.52" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3B2 B2C2"/>
    </vehicle>
    <vehicle id="1550" depart="2214.95" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="1551" depart="2216.38" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="1552" depart="2217.81" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="1553" depart="2219.24" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1554" depart="2220.67" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1555" depart="2222.10" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1556" depart="2223.52" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1D1"/>
    </vehicle>
    <vehicle id="1557" depart="2224.95" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1558" depart="2226.38" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1559" depart="2227.81" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1560" depart="2229.24" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1561" depart="2230.67" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1562" depart="2232.10" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1563" depart="2233.53" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1564" depart="2234.96" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1565" depart="2236.39" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1566" depart="2237.81" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1567" depart="2239.24" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1568" depart="2240.67" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1"/>
    </vehicle>
    <vehicle id="1569" depart="2242.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1570" depart="2243.53" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1571" depart="2244.96" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="1572" depart="2246.39" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1573" depart="2247.82" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1574" depart="2249.25" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="1575" depart="2250.68" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1576" depart="2252.10" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1577" depart="2253.53" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1578" depart="2254.96" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1579" depart="2256.39" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1580" depart="2257.82" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1581" depart="2259.25" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1582" depart="2260.68" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1583" depart="2262.11" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1584" depart="2263.54" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="1585" depart="2264.97" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1586" depart="2266.39" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1587" depart="2267.82" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1588" depart="2269.25" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1589" depart="2270.68" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1590" depart="2272.11" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1591" depart="2273.54" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1592" depart="2274.97" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1593" depart="2276.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1594" depart="2277.83" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1595" depart="2279.26" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1596" depart="2280.68" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1597" depart="2282.11" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1598" depart="2283.54" departLane="best" departSpeed="max">
        <route edges="B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1599" depart="2284.97" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1600" depart="2286.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="1601" depart="2287.83" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1602" depart="2289.26" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1603" depart="2290.69" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="1604" depart="2292.12" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2"/>
    </vehicle>
    <vehicle id="1605" depart="2293.55" departLane="best" departSpeed="max">
        <route edges="B1B0"/>
    </vehicle>
    <vehicle id="1606" depart="2294.97" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="1607" depart="2296.40" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1608" depart="2297.83" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1609" depart="2299.26" departLane="best" departSpeed="max">
        <route edges="B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1610" depart="2300.69" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="1611" depart="2302.12" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1612" depart="2303.55" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1613" depart="2304.98" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1614" depart="2306.41" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1615" depart="2307.84" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1616" depart="2309.26" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1617" depart="2310.69" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1618" depart="2312.12" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="1619" depart="2313.55" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="1620" depart="2314.98" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1621" depart="2316.41" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1622" depart="2317.84" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1623" depart="2319.27" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="1624" depart="2320.70" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1625" depart="2322.13" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1"/>
    </vehicle>
    <vehicle id="1626" depart="2323.55" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1627" depart="2324.98" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1628" depart="2326.41" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1629" depart="2327.84" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="1630" depart="2329.27" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1631" depart="2330.70" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="1632" depart="2332.13" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1633" depart="2333.56" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="1634" depart="2334.99" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1635" depart="2336.42" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1636" depart="2337.84" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="1637" depart="2339.27" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="1638" depart="2340.70" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1639" depart="2342.13" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1640" depart="2343.56" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1641" depart="2344.99" departLane="best" departSpeed="max">
        <route edges="C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1642" depart="2346.42" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1643" depart="2347.85" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1644" depart="2349.28" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1645" depart="2350.71" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1646" depart="2352.13" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1647" depart="2353.56" departLane="best" departSpeed="max">
        <route edges="D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1648" depart="2354.99" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="1649" depart="2356.42" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="1650" depart="2357.85" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1651" depart="2359.28" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1652" depart="2360.71" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="1653" depart="2362.14" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1654" depart="2363.57" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1655" depart="2365.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1D0"/>
    </vehicle>
    <vehicle id="1656" depart="2366.42" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1657" depart="2367.85" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1658" depart="2369.28" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1659" depart="2370.71" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1660" depart="2372.14" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1661" depart="2373.57" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="1662" depart="2375.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1663" depart="2376.43" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="1664" depart="2377.86" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1665" depart="2379.29" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="1666" depart="2380.71" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1667" depart="2382.14" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1668" depart="2383.57" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1669" depart="2385.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1670" depart="2386.43" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="1671" depart="2387.86" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1672" depart="2389.29" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="1673" depart="2390.72" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1674" depart="2392.15" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="1675" depart="2393.58" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1676" depart="2395.00" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1677" depart="2396.43" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1678" depart="2397.86" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1679" depart="2399.29" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1680" depart="2400.72" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1681" depart="2402.15" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1682" depart="2403.58" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1683" depart="2405.01" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1684" depart="2406.44" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1685" depart="2407.87" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1686" depart="2409.29" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1687" depart="2410.72" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1688" depart="2412.15" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1689" depart="2413.58" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1690" depart="2415.01" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1691" depart="2416.44" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1692" depart="2417.87" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1693" depart="2419.30" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="1694" depart="2420.73" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1695" depart="2422.16" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1696" depart="2423.58" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1697" depart="2425.01" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1698" depart="2426.44" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1699" depart="2427.87" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1700" depart="2429.30" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="1701" depart="2430.73" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="1702" depart="2432.16" departLane="best" departSpeed="max">
        <route edges="D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1703" depart="2433.59" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1704" depart="2435.02" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1705" depart="2436.45" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="1706" depart="2437.87" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1707" depart="2439.30" departLane="best" departSpeed="max">
        <route edges="D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1708" depart="2440.73" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="1709" depart="2442.16" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="1710" depart="2443.59" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1711" depart="2445.02" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1712" depart="2446.45" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1713" depart="2447.88" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1714" depart="2449.31" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1715" depart="2450.74" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1716" depart="2452.16" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="1717" depart="2453.59" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1718" depart="2455.02" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1719" depart="2456.45" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1720" depart="2457.88" departLane="best" departSpeed="max">
        <route edges="B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1721" depart="2459.31" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1722" depart="2460.74" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1723" depart="2462.17" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="1724" depart="2463.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1725" depart="2465.03" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1726" depart="2466.45" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1727" depart="2467.88" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="1728" depart="2469.31" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B2 B2B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1729" depart="2470.74" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="1730" depart="2472.17" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1731" depart="2473.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1732" depart="2475.03" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="1733" depart="2476.46" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1734" depart="2477.89" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1735" depart="2479.32" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1736" depart="2480.74" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1737" depart="2482.17" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1738" depart="2483.60" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1739" depart="2485.03" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1740" depart="2486.46" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1741" depart="2487.89" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1742" depart="2489.32" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="1743" depart="2490.75" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1744" depart="2492.18" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="1745" depart="2493.61" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1746" depart="2495.03" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1747" depart="2496.46" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1748" depart="2497.89" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3"/>
    </vehicle>
    <vehicle id="1749" depart="2499.32" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1750" depart="2500.75" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1751" depart="2502.18" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1752" depart="2503.61" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1753" depart="2505.04" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1754" depart="2506.47" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1755" depart="2507.90" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1756" depart="2509.32" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="1757" depart="2510.75" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1758" depart="2512.18" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1759" depart="2513.61" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1760" depart="2515.04" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1761" depart="2516.47" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1762" depart="2517.90" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="1763" depart="2519.33" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1764" depart="2520.76" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1765" depart="2522.19" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1766" depart="2523.61" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="1767" depart="2525.04" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1768" depart="2526.47" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1769" depart="2527.90" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1"/>
    </vehicle>
    <vehicle id="1770" depart="2529.33" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1771" depart="2530.76" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1772" depart="2532.19" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="1773" depart="2533.62" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1774" depart="2535.05" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1775" depart="2536.48" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1776" depart="2537.90" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1777" depart="2539.33" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="1778" depart="2540.76" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1"/>
    </vehicle>
    <vehicle id="1779" depart="2542.19" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1780" depart="2543.62" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1781" depart="2545.05" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1782" depart="2546.48" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1783" depart="2547.91" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1784" depart="2549.34" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1785" depart="2550.77" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1786" depart="2552.19" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1787" depart="2553.62" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1788" depart="2555.05" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="1789" depart="2556.48" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1790" depart="2557.91" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="1791" depart="2559.34" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1792" depart="2560.77" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1793" depart="2562.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1794" depart="2563.63" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1795" depart="2565.06" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1796" depart="2566.48" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1797" depart="2567.91" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1798" depart="2569.34" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1799" depart="2570.77" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1800" depart="2572.20" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1801" depart="2573.63" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1802" depart="2575.06" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1803" depart="2576.49" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1804" depart="2577.92" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1805" depart="2579.35" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1806" depart="2580.77" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1807" depart="2582.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1808" depart="2583.63" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1809" depart="2585.06" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1810" depart="2586.49" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1811" depart="2587.92" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1812" depart="2589.35" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1813" depart="2590.78" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1814" depart="2592.21" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1815" depart="2593.64" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1816" depart="2595.06" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1817" depart="2596.49" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1818" depart="2597.92" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1819" depart="2599.35" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1820" depart="2600.78" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="1821" depart="2602.21" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1822" depart="2603.64" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1823" depart="2605.07" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1824" depart="2606.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1825" depart="2607.93" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1826" depart="2609.35" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3"/>
    </vehicle>
    <vehicle id="1827" depart="2610.78" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="1828" depart="2612.21" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1829" depart="2613.64" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1830" depart="2615.07" departLane="best" departSpeed="max">
        <route edges="A1B1"/>
    </vehicle>
    <vehicle id="1831" depart="2616.50" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1832" depart="2617.93" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1833" depart="2619.36" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1834" depart="2620.79" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1835" depart="2622.22" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="1836" depart="2623.64" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1837" depart="2625.07" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1838" depart="2626.50" departLane="best" departSpeed="max">
        <route edges="D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1839" depart="2627.93" departLane="best" departSpeed="max">
        <route edges="C1C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="1840" depart="2629.36" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1841" depart="2630.79" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1842" depart="2632.22" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1843" depart="2633.65" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1844" depart="2635.08" departLane="best" departSpeed="max">
        <route edges="C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1845" depart="2636.51" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1846" depart="2637.93" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1847" depart="2639.36" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="1848" depart="2640.79" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1849" depart="2642.22" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1850" depart="2643.65" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="1851" depart="2645.08" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="1852" depart="2646.51" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1853" depart="2647.94" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1854" depart="2649.37" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1855" depart="2650.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="1856" depart="2652.22" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1857" depart="2653.65" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="1858" depart="2655.08" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1859" depart="2656.51" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1860" depart="2657.94" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1861" depart="2659.37" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1862" depart="2660.80" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1863" depart="2662.23" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1864" depart="2663.66" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1865" depart="2665.09" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1866" depart="2666.51" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1C1 C1B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="1867" depart="2667.94" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="1868" depart="2669.37" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1"/>
    </vehicle>
    <vehicle id="1869" depart="2670.80" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="1870" depart="2672.23" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1871" depart="2673.66" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1872" depart="2675.09" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1873" depart="2676.52" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1874" depart="2677.95" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="1875" depart="2679.38" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="1876" depart="2680.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1877" depart="2682.23" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1878" depart="2683.66" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1879" depart="2685.09" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1880" depart="2686.52" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1881" depart="2687.95" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2B2"/>
    </vehicle>
    <vehicle id="1882" depart="2689.38" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="1883" depart="2690.81" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1884" depart="2692.24" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1885" depart="2693.67" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1886" depart="2695.09" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1887" depart="2696.52" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1888" depart="2697.95" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1889" depart="2699.38" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1890" depart="2700.81" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1891" depart="2702.24" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1892" depart="2703.67" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1893" depart="2705.10" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1894" depart="2706.53" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1895" depart="2707.96" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="1896" depart="2709.38" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1897" depart="2710.81" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1898" depart="2712.24" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="1899" depart="2713.67" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1900" depart="2715.10" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1901" depart="2716.53" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1902" depart="2717.96" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1903" depart="2719.39" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1904" depart="2720.82" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1905" depart="2722.25" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="1906" depart="2723.67" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1907" depart="2725.10" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="1908" depart="2726.53" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1909" depart="2727.96" departLane="best" departSpeed="max">
        <route edges="B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1910" depart="2729.39" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1911" depart="2730.82" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="1912" depart="2732.25" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="1913" depart="2733.68" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="1914" depart="2735.11" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1915" depart="2736.54" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1916" depart="2737.96" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="1917" depart="2739.39" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1918" depart="2740.82" departLane="best" departSpeed="max">
        <route edges="C0C1"/>
    </vehicle>
    <vehicle id="1919" depart="2742.25" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1920" depart="2743.68" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="1921" depart="2745.11" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1922" depart="2746.54" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1923" depart="2747.97" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1924" depart="2749.40" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1925" depart="2750.83" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1926" depart="2752.25" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="1927" depart="2753.68" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1928" depart="2755.11" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1929" depart="2756.54" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1930" depart="2757.97" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1931" depart="2759.40" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="1932" depart="2760.83" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1933" depart="2762.26" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1934" depart="2763.69" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="1935" depart="2765.12" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="1936" depart="2766.54" departLane="best" departSpeed="max">
        <route edges="D0C0 C0C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="1937" depart="2767.97" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1938" depart="2769.40" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="1939" depart="2770.83" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1940" depart="2772.26" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1941" depart="2773.69" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="1942" depart="2775.12" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1943" depart="2776.55" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1944" depart="2777.98" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1945" depart="2779.41" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1946" depart="2780.83" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1947" depart="2782.26" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1948" depart="2783.69" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1949" depart="2785.12" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1950" depart="2786.55" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1951" depart="2787.98" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1952" depart="2789.41" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1953" depart="2790.84" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1954" depart="2792.27" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1955" depart="2793.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="1956" depart="2795.12" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="1957" depart="2796.55" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="1958" depart="2797.98" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1959" depart="2799.41" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1960" depart="2800.84" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="1961" depart="2802.27" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="1962" depart="2803.70" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1963" depart="2805.13" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="1964" depart="2806.56" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="1965" depart="2807.99" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="1966" depart="2809.41" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1967" depart="2810.84" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="1968" depart="2812.27" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="1969" depart="2813.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1970" depart="2815.13" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="1971" depart="2816.56" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1972" depart="2817.99" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1973" depart="2819.42" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="1974" depart="2820.85" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1975" depart="2822.28" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1976" depart="2823.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1977" depart="2825.13" departLane="best" departSpeed="max">
        <route edges="A2A3 A3top0"/>
    </vehicle>
    <vehicle id="1978" depart="2826.56" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1979" depart="2827.99" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1980" depart="2829.42" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="1981" depart="2830.85" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="1982" depart="2832.28" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1983" depart="2833.71" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="1984" depart="2835.14" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="1985" depart="2836.57" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2"/>
    </vehicle>
    <vehicle id="1986" depart="2837.99" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2"/>
    </vehicle>
    <vehicle id="1987" depart="2839.42" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="1988" depart="2840.85" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="1989" depart="2842.28" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="1990" depart="2843.71" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1991" depart="2845.14" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="1992" depart="2846.57" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1993" depart="2848.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="1994" depart="2849.43" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1995" depart="2850.86" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="1996" depart="2852.28" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="1997" depart="2853.71" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1998" depart="2855.14" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="1999" depart="2856.57" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="2000" depart="2858.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="2001" depart="2859.43" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3"/>
    </vehicle>
    <vehicle id="2002" depart="2860.86" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2003" depart="2862.29" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2004" depart="2863.72" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="2005" depart="2865.15" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2006" depart="2866.57" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2007" depart="2868.00" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2008" depart="2869.43" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="2009" depart="2870.86" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="2010" depart="2872.29" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2011" depart="2873.72" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="2012" depart="2875.15" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2013" depart="2876.58" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="2014" depart="2878.01" departLane="best" departSpeed="max">
        <route edges="C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2015" depart="2879.44" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2016" depart="2880.86" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="2017" depart="2882.29" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2018" depart="2883.72" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2019" depart="2885.15" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2B3 B3A3"/>
    </vehicle>
    <vehicle id="2020" depart="2886.58" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="2021" depart="2888.01" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="2022" depart="2889.44" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="2023" depart="2890.87" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2024" depart="2892.30" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2025" depart="2893.73" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="2026" depart="2895.15" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2027" depart="2896.58" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="2028" depart="2898.01" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="2029" depart="2899.44" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2030" depart="2900.87" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2031" depart="2902.30" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2032" depart="2903.73" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2033" depart="2905.16" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2034" depart="2906.59" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="2035" depart="2908.02" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="2036" depart="2909.44" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2037" depart="2910.87" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="2038" depart="2912.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2039" depart="2913.73" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2040" depart="2915.16" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2041" depart="2916.59" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2042" depart="2918.02" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="2043" depart="2919.45" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2044" depart="2920.88" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2C3"/>
    </vehicle>
    <vehicle id="2045" depart="2922.31" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2046" depart="2923.73" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2047" depart="2925.16" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="2048" depart="2926.59" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="2049" depart="2928.02" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2050" depart="2929.45" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="2051" depart="2930.88" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2052" depart="2932.31" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2053" depart="2933.74" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="2054" depart="2935.17" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3B2"/>
    </vehicle>
    <vehicle id="2055" depart="2936.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2056" depart="2938.02" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2057" depart="2939.45" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1C2 C2C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="2058" depart="2940.88" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="2059" depart="2942.31" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2060" depart="2943.74" departLane="best" departSpeed="max">
        <route edges="C3D3 D3D2 D2C2 C2B2 B2A2 A2A3"/>
    </vehicle>
    <vehicle id="2061" depart="2945.17" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="2062" depart="2946.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2063" depart="2948.03" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="2064" depart="2949.46" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3"/>
    </vehicle>
    <vehicle id="2065" depart="2950.89" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2066" depart="2952.31" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2067" depart="2953.74" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2068" depart="2955.17" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="2069" depart="2956.60" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="2070" depart="2958.03" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="2071" depart="2959.46" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2072" depart="2960.89" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2073" depart="2962.32" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="2074" depart="2963.75" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2075" depart="2965.18" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="2076" depart="2966.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2077" depart="2968.03" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1B1"/>
    </vehicle>
    <vehicle id="2078" depart="2969.46" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="2079" depart="2970.89" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="2080" depart="2972.32" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="2081" depart="2973.75" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="2082" depart="2975.18" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2083" depart="2976.61" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="2084" depart="2978.04" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2085" depart="2979.47" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2086" depart="2980.89" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="2087" depart="2982.32" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2088" depart="2983.75" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2089" depart="2985.18" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="2090" depart="2986.61" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="2091" depart="2988.04" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2092" depart="2989.47" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2093" depart="2990.90" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="2094" depart="2992.33" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2095" depart="2993.76" departLane="best" departSpeed="max">
        <route edges="B3C3 C3C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="2096" depart="2995.18" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2097" depart="2996.61" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2098" depart="2998.04" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2099" depart="2999.47" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2100" depart="3000.90" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="2101" depart="3002.33" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2B1"/>
    </vehicle>
    <vehicle id="2102" depart="3003.76" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2103" depart="3005.19" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="2104" depart="3006.62" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2105" depart="3008.05" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="2106" depart="3009.47" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2107" depart="3010.90" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="2108" depart="3012.33" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="2109" depart="3013.76" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2110" depart="3015.19" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0C0"/>
    </vehicle>
    <vehicle id="2111" depart="3016.62" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="2112" depart="3018.05" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2113" depart="3019.48" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="2114" depart="3020.91" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2115" depart="3022.34" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="2116" depart="3023.76" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2117" depart="3025.19" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2118" depart="3026.62" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2119" depart="3028.05" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="2120" depart="3029.48" departLane="best" departSpeed="max">
        <route edges="B2B3 B3C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2121" depart="3030.91" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="2122" depart="3032.34" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2123" depart="3033.77" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2124" depart="3035.20" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="2125" depart="3036.63" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2126" depart="3038.05" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2127" depart="3039.48" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2128" depart="3040.91" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2129" depart="3042.34" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="2130" depart="3043.77" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2131" depart="3045.20" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="2132" depart="3046.63" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="2133" depart="3048.06" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="2134" depart="3049.49" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="2135" depart="3050.92" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2136" depart="3052.34" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="2137" depart="3053.77" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2138" depart="3055.20" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="2139" depart="3056.63" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2140" depart="3058.06" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2141" depart="3059.49" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="2142" depart="3060.92" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2143" depart="3062.35" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="2144" depart="3063.78" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2145" depart="3065.21" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2146" depart="3066.63" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2147" depart="3068.06" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2148" depart="3069.49" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2149" depart="3070.92" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2150" depart="3072.35" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3top2"/>
    </vehicle>
    <vehicle id="2151" depart="3073.78" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2152" depart="3075.21" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="2153" depart="3076.64" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2154" depart="3078.07" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2155" depart="3079.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2156" depart="3080.92" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2157" depart="3082.35" departLane="best" departSpeed="max">
        <route edges="C1C0 C0D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="2158" depart="3083.78" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="2159" depart="3085.21" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2160" depart="3086.64" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2161" depart="3088.07" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3C3 C3C2"/>
    </vehicle>
    <vehicle id="2162" depart="3089.50" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="2163" depart="3090.93" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2164" depart="3092.36" departLane="best" departSpeed="max">
        <route edges="D0D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2165" depart="3093.79" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="2166" depart="3095.21" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="2167" depart="3096.64" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2168" depart="3098.07" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="2169" depart="3099.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2"/>
    </vehicle>
    <vehicle id="2170" depart="3100.93" departLane="best" departSpeed="max">
        <route edges="D1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2171" depart="3102.36" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2172" depart="3103.79" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2173" depart="3105.22" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="2174" depart="3106.65" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="2175" depart="3108.08" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2176" depart="3109.50" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2177" depart="3110.93" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2178" depart="3112.36" departLane="best" departSpeed="max">
        <route edges="B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2179" depart="3113.79" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3C3"/>
    </vehicle>
    <vehicle id="2180" depart="3115.22" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2181" depart="3116.65" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2182" depart="3118.08" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="2183" depart="3119.51" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2"/>
    </vehicle>
    <vehicle id="2184" depart="3120.94" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="2185" depart="3122.37" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2186" depart="3123.79" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2187" depart="3125.22" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="2188" depart="3126.65" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="2189" depart="3128.08" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="2190" depart="3129.51" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2191" depart="3130.94" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2192" depart="3132.37" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3D3"/>
    </vehicle>
    <vehicle id="2193" depart="3133.80" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="2194" depart="3135.23" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2195" depart="3136.66" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2196" depart="3138.08" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2197" depart="3139.51" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2198" depart="3140.94" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="2199" depart="3142.37" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="2200" depart="3143.80" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="2201" depart="3145.23" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2202" depart="3146.66" departLane="best" departSpeed="max">
        <route edges="C2C3 C3B3 B3B2 B2A2"/>
    </vehicle>
    <vehicle id="2203" depart="3148.09" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2C3"/>
    </vehicle>
    <vehicle id="2204" depart="3149.52" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2205" depart="3150.95" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="2206" depart="3152.37" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2207" depart="3153.80" departLane="best" departSpeed="max">
        <route edges="A3B3 B3C3 C3C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="2208" depart="3155.23" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2209" depart="3156.66" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2210" depart="3158.09" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3A3 A3A2"/>
    </vehicle>
    <vehicle id="2211" depart="3159.52" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="2212" depart="3160.95" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0"/>
    </vehicle>
    <vehicle id="2213" depart="3162.38" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="2214" depart="3163.81" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2215" depart="3165.24" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="2216" depart="3166.66" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="2217" depart="3168.09" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2218" depart="3169.52" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="2219" depart="3170.95" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2220" depart="3172.38" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="2221" depart="3173.81" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2222" depart="3175.24" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2223" depart="3176.67" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2224" depart="3178.10" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="2225" depart="3179.53" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2D2"/>
    </vehicle>
    <vehicle id="2226" depart="3180.95" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="2227" depart="3182.38" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="2228" depart="3183.81" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2229" depart="3185.24" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2230" depart="3186.67" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2231" depart="3188.10" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2232" depart="3189.53" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="2233" depart="3190.96" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2234" depart="3192.39" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2235" depart="3193.82" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="2236" depart="3195.24" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="2237" depart="3196.67" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="2238" depart="3198.10" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2239" depart="3199.53" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="2240" depart="3200.96" departLane="best" departSpeed="max">
        <route edges="D2C2 C2B2"/>
    </vehicle>
    <vehicle id="2241" depart="3202.39" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2D2 D2D1 D1C1"/>
    </vehicle>
    <vehicle id="2242" depart="3203.82" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2243" depart="3205.25" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="2244" depart="3206.68" departLane="best" departSpeed="max">
        <route edges="top3D3 D3C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="2245" depart="3208.11" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="2246" depart="3209.53" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2247" depart="3210.96" departLane="best" departSpeed="max">
        <route edges="D1D2 D2C2 C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2248" depart="3212.39" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="2249" depart="3213.82" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="2250" depart="3215.25" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2251" depart="3216.68" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="2252" depart="3218.11" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2253" depart="3219.54" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2254" depart="3220.97" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2255" depart="3222.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2"/>
    </vehicle>
    <vehicle id="2256" depart="3223.82" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="2257" depart="3225.25" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2258" depart="3226.68" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2259" depart="3228.11" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="2260" depart="3229.54" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3top2"/>
    </vehicle>
    <vehicle id="2261" depart="3230.97" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2262" depart="3232.40" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2263" depart="3233.83" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2right2"/>
    </vehicle>
    <vehicle id="2264" depart="3235.26" departLane="best" departSpeed="max">
        <route edges="D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2265" depart="3236.69" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="2266" depart="3238.11" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2267" depart="3239.54" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="2268" depart="3240.97" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="2269" depart="3242.40" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2270" depart="3243.83" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2271" depart="3245.26" departLane="best" departSpeed="max">
        <route edges="A3A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="2272" depart="3246.69" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2273" depart="3248.12" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2274" depart="3249.55" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2275" depart="3250.98" departLane="best" departSpeed="max">
        <route edges="C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2276" depart="3252.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2277" depart="3253.83" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2278" depart="3255.26" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="2279" depart="3256.69" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="2280" depart="3258.12" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2281" depart="3259.55" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="2282" depart="3260.98" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2283" depart="3262.41" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2284" depart="3263.84" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2285" depart="3265.27" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2286" depart="3266.69" departLane="best" departSpeed="max">
        <route edges="A3B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="2287" depart="3268.12" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2288" depart="3269.55" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="2289" depart="3270.98" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2290" depart="3272.41" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="2291" depart="3273.84" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2292" depart="3275.27" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2293" depart="3276.70" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2294" depart="3278.13" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2295" depart="3279.56" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2B3"/>
    </vehicle>
    <vehicle id="2296" depart="3280.98" departLane="best" departSpeed="max">
        <route edges="C1D1 D1D2 D2C2 C2B2 B2B3 B3C3"/>
    </vehicle>
    <vehicle id="2297" depart="3282.41" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="2298" depart="3283.84" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2C3 C3B3"/>
    </vehicle>
    <vehicle id="2299" depart="3285.27" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2300" depart="3286.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2301" depart="3288.13" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2302" depart="3289.56" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2303" depart="3290.99" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2304" depart="3292.42" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2305" depart="3293.85" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2306" depart="3295.27" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2307" depart="3296.70" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2308" depart="3298.13" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2309" depart="3299.56" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2310" depart="3300.99" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="2311" depart="3302.42" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2312" depart="3303.85" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2313" depart="3305.28" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="2314" depart="3306.71" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2315" depart="3308.14" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3C3"/>
    </vehicle>
    <vehicle id="2316" depart="3309.56" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2317" depart="3310.99" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2318" depart="3312.42" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2319" depart="3313.85" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2320" depart="3315.28" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2C2 C2C3"/>
    </vehicle>
    <vehicle id="2321" depart="3316.71" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2322" depart="3318.14" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3B3"/>
    </vehicle>
    <vehicle id="2323" depart="3319.57" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2324" depart="3321.00" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2325" depart="3322.43" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2326" depart="3323.85" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="2327" depart="3325.28" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2328" depart="3326.71" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2329" depart="3328.14" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="2330" depart="3329.57" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="2331" depart="3331.00" departLane="best" departSpeed="max">
        <route edges="left3A3 A3A2 A2B2"/>
    </vehicle>
    <vehicle id="2332" depart="3332.43" departLane="best" departSpeed="max">
        <route edges="D2C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2333" depart="3333.86" departLane="best" departSpeed="max">
        <route edges="D1C1 C1B1 B1A1 A1A2 A2A3 A3left3"/>
    </vehicle>
    <vehicle id="2334" depart="3335.29" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2335" depart="3336.72" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2336" depart="3338.14" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="2337" depart="3339.57" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2338" depart="3341.00" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2339" depart="3342.43" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1"/>
    </vehicle>
    <vehicle id="2340" depart="3343.86" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="2341" depart="3345.29" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2C3 C3B3 B3top1"/>
    </vehicle>
    <vehicle id="2342" depart="3346.72" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="2343" depart="3348.15" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2344" depart="3349.58" departLane="best" departSpeed="max">
        <route edges="C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2345" depart="3351.01" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2B2 B2C2 C2D2 D2D3"/>
    </vehicle>
    <vehicle id="2346" depart="3352.43" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2347" depart="3353.86" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2348" depart="3355.29" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="2349" depart="3356.72" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2350" depart="3358.15" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2351" depart="3359.58" departLane="best" departSpeed="max">
        <route edges="C0D0 D0D1 D1D2 D2right2"/>
    </vehicle>
    <vehicle id="2352" depart="3361.01" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2353" depart="3362.44" departLane="best" departSpeed="max">
        <route edges="D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2354" depart="3363.87" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="2355" depart="3365.30" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2356" depart="3366.72" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="2357" depart="3368.15" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2358" depart="3369.58" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2359" depart="3371.01" departLane="best" departSpeed="max">
        <route edges="D3C3 C3C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="2360" depart="3372.44" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2361" depart="3373.87" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="2362" depart="3375.30" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="2363" depart="3376.73" departLane="best" departSpeed="max">
        <route edges="B3B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="2364" depart="3378.16" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2365" depart="3379.59" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2366" depart="3381.01" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2367" depart="3382.44" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1D1 D1D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="2368" depart="3383.87" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2369" depart="3385.30" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="2370" depart="3386.73" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="2371" depart="3388.16" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="2372" depart="3389.59" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2373" depart="3391.02" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2C2 C2D2"/>
    </vehicle>
    <vehicle id="2374" depart="3392.45" departLane="best" departSpeed="max">
        <route edges="D3C3 C3B3 B3A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2375" depart="3393.88" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2376" depart="3395.30" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="2377" depart="3396.73" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2378" depart="3398.16" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B3"/>
    </vehicle>
    <vehicle id="2379" depart="3399.59" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2380" depart="3401.02" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2381" depart="3402.45" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="2382" depart="3403.88" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="2383" depart="3405.31" departLane="best" departSpeed="max">
        <route edges="C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2384" depart="3406.74" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2385" depart="3408.17" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3"/>
    </vehicle>
    <vehicle id="2386" depart="3409.59" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2387" depart="3411.02" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="2388" depart="3412.45" departLane="best" departSpeed="max">
        <route edges="C2C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2389" depart="3413.88" departLane="best" departSpeed="max">
        <route edges="top1B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2390" depart="3415.31" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="2391" depart="3416.74" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2392" depart="3418.17" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2393" depart="3419.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2394" depart="3421.03" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2395" depart="3422.46" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="2396" depart="3423.88" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C2 C2C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="2397" depart="3425.31" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2398" depart="3426.74" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2C1 C1D1"/>
    </vehicle>
    <vehicle id="2399" depart="3428.17" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="2400" depart="3429.60" departLane="best" departSpeed="max">
        <route edges="top2C3 C3D3 D3D2 D2D1 D1D0 D0C0 C0C1"/>
    </vehicle>
    <vehicle id="2401" depart="3431.03" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1 D1right1"/>
    </vehicle>
    <vehicle id="2402" depart="3432.46" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2403" depart="3433.89" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2404" depart="3435.32" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="2405" depart="3436.75" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2406" depart="3438.17" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2407" depart="3439.60" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3D2 D2C2"/>
    </vehicle>
    <vehicle id="2408" depart="3441.03" departLane="best" departSpeed="max">
        <route edges="A1A2 A2A3 A3B3 B3top1"/>
    </vehicle>
    <vehicle id="2409" depart="3442.46" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2410" depart="3443.89" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="2411" depart="3445.32" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2412" depart="3446.75" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="2413" depart="3448.18" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0D1 D1D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2414" depart="3449.61" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="2415" depart="3451.04" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2416" depart="3452.46" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2417" depart="3453.89" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2418" depart="3455.32" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2419" depart="3456.75" departLane="best" departSpeed="max">
        <route edges="B3C3"/>
    </vehicle>
    <vehicle id="2420" depart="3458.18" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="2421" depart="3459.61" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2422" depart="3461.04" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0D0 D0D1 D1C1"/>
    </vehicle>
    <vehicle id="2423" depart="3462.47" departLane="best" departSpeed="max">
        <route edges="bottom3D0 D0C0 C0B0 B0B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2424" depart="3463.90" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2425" depart="3465.33" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1A0 A0B0 B0C0 C0D0 D0right0"/>
    </vehicle>
    <vehicle id="2426" depart="3466.75" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2427" depart="3468.18" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="2428" depart="3469.61" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2429" depart="3471.04" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="2430" depart="3472.47" departLane="best" departSpeed="max">
        <route edges="D2D3 D3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2431" depart="3473.90" departLane="best" departSpeed="max">
        <route edges="C2D2 D2D1 D1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2432" depart="3475.33" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="2433" depart="3476.76" departLane="best" departSpeed="max">
        <route edges="C1C2 C2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2434" depart="3478.19" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="2435" depart="3479.62" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0D0 D0D1"/>
    </vehicle>
    <vehicle id="2436" depart="3481.04" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="2437" depart="3482.47" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="2438" depart="3483.90" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="2439" depart="3485.33" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3right3"/>
    </vehicle>
    <vehicle id="2440" depart="3486.76" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2C2 C2C1"/>
    </vehicle>
    <vehicle id="2441" depart="3488.19" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2442" depart="3489.62" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2443" depart="3491.05" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2444" depart="3492.48" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2445" depart="3493.91" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2446" depart="3495.33" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3"/>
    </vehicle>
    <vehicle id="2447" depart="3496.76" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1C2 C2C3 C3top2"/>
    </vehicle>
    <vehicle id="2448" depart="3498.19" departLane="best" departSpeed="max">
        <route edges="D3D2 D2C2 C2B2 B2B3"/>
    </vehicle>
    <vehicle id="2449" depart="3499.62" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="2450" depart="3501.05" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2451" depart="3502.48" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="2452" depart="3503.91" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3B2"/>
    </vehicle>
    <vehicle id="2453" depart="3505.34" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2454" depart="3506.77" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2455" depart="3508.20" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0"/>
    </vehicle>
    <vehicle id="2456" depart="3509.62" departLane="best" departSpeed="max">
        <route edges="top1B3 B3C3 C3D3 D3top3"/>
    </vehicle>
    <vehicle id="2457" depart="3511.05" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2458" depart="3512.48" departLane="best" departSpeed="max">
        <route edges="top1B3 B3B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="2459" depart="3513.91" departLane="best" departSpeed="max">
        <route edges="D1D2 D2right2"/>
    </vehicle>
    <vehicle id="2460" depart="3515.34" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3C3 C3D3 D3D2"/>
    </vehicle>
    <vehicle id="2461" depart="3516.77" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="2462" depart="3518.20" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="2463" depart="3519.63" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2464" depart="3521.06" departLane="best" departSpeed="max">
        <route edges="top3D3 D3D2 D2D1"/>
    </vehicle>
    <vehicle id="2465" depart="3522.49" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2466" depart="3523.91" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2467" depart="3525.34" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2468" depart="3526.77" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="2469" depart="3528.20" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2470" depart="3529.63" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2471" depart="3531.06" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2C2 C2D2 D2right2"/>
    </vehicle>
    <vehicle id="2472" depart="3532.49" departLane="best" departSpeed="max">
        <route edges="top2C3 C3C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="2473" depart="3533.92" departLane="best" departSpeed="max">
        <route edges="right3D3 D3D2 D2D1 D1D0 D0bottom3"/>
    </vehicle>
    <vehicle id="2474" depart="3535.35" departLane="best" departSpeed="max">
        <route edges="top2C3 C3B3 B3A3 A3left3"/>
    </vehicle>
    <vehicle id="2475" depart="3536.78" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="2476" depart="3538.20" departLane="best" departSpeed="max">
        <route edges="right0D0 D0C0 C0C1 C1C2 C2D2 D2D1"/>
    </vehicle>
    <vehicle id="2477" depart="3539.63" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2478" depart="3541.06" departLane="best" departSpeed="max">
        <route edges="A3A2 A2B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2479" depart="3542.49" departLane="best" departSpeed="max">
        <route edges="right2D2 D2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="2480" depart="3543.92" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2481" depart="3545.35" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2482" depart="3546.78" departLane="best" departSpeed="max">
        <route edges="right1D1 D1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2483" depart="3548.21" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="2484" depart="3549.64" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="2485" depart="3551.07" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2B3 B3C3 C3C2"/>
    </vehicle>
    <vehicle id="2486" depart="3552.49" departLane="best" departSpeed="max">
        <route edges="right3D3 D3C3 C3B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2487" depart="3553.92" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1D1 D1D2 D2C2"/>
    </vehicle>
    <vehicle id="2488" depart="3555.35" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2489" depart="3556.78" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2490" depart="3558.21" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2491" depart="3559.64" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="2492" depart="3561.07" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="2493" depart="3562.50" departLane="best" departSpeed="max">
        <route edges="right2D2 D2D3 D3top3"/>
    </vehicle>
    <vehicle id="2494" depart="3563.93" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="2495" depart="3565.36" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D0 D0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2496" depart="3566.78" departLane="best" departSpeed="max">
        <route edges="B3A3 A3A2 A2A1 A1B1 B1C1 C1D1 D1right1"/>
    </vehicle>
    <vehicle id="2497" depart="3568.21" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="2498" depart="3569.64" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2499" depart="3571.07" departLane="best" departSpeed="max">
        <route edges="right1D1 D1D2 D2D3 D3C3 C3B3"/>
    </vehicle>
    <vehicle id="2500" depart="3572.50" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="2501" depart="3573.93" departLane="best" departSpeed="max">
        <route edges="C1B1"/>
    </vehicle>
    <vehicle id="2502" depart="3575.36" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1C0 C0D0"/>
    </vehicle>
    <vehicle id="2503" depart="3576.79" departLane="best" departSpeed="max">
        <route edges="D2D1 D1C1 C1B1 B1B2 B2B3 B3top1"/>
    </vehicle>
    <vehicle id="2504" depart="3578.22" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="2505" depart="3579.65" departLane="best" departSpeed="max">
        <route edges="C3B3 B3B2 B2B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="2506" depart="3581.07" departLane="best" departSpeed="max">
        <route edges="right0D0 D0D1 D1right1"/>
    </vehicle>
    <vehicle id="2507" depart="3582.50" departLane="best" departSpeed="max">
        <route edges="top0A3 A3A2 A2left2"/>
    </vehicle>
    <vehicle id="2508" depart="3583.93" departLane="best" departSpeed="max">
        <route edges="B3B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="2509" depart="3585.36" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="2510" depart="3586.79" departLane="best" departSpeed="max">
        <route edges="B2B3 B3A3 A3top0"/>
    </vehicle>
    <vehicle id="2511" depart="3588.22" departLane="best" departSpeed="max">
        <route edges="A2A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2512" depart="3589.65" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2A3 A3B3 B3C3 C3D3 D3right3"/>
    </vehicle>
    <vehicle id="2513" depart="3591.08" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3D3 D3D2 D2D1 D1D0 D0right0"/>
    </vehicle>
    <vehicle id="2514" depart="3592.51" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1D1 D1D2"/>
    </vehicle>
    <vehicle id="2515" depart="3593.94" departLane="best" departSpeed="max">
        <route edges="D1D0 D0C0 C0B0 B0A0 A0A1 A1A2 A2A3 A3top0"/>
    </vehicle>
    <vehicle id="2516" depart="3595.36" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="2517" depart="3596.79" departLane="best" departSpeed="max">
        <route edges="top0A3 A3B3 B3C3 C3C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="2518" depart="3598.22" departLane="best" departSpeed="max">
        <route edges="left3A3 A3B3 B3C3 C3C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="2519" depart="3599.65" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
</routes>
