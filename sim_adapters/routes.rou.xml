<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 15:30:18.132437 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/root/.cache/detrive/sumo/grid3-aec75a153c8f.net.xml"/>
    <output-trip-file value="/tmp/detrive-sumo-wzykt2h2/trips.xml"/>
    <trip-attributes value="departLane=&quot;best&quot; departSpeed=&quot;max&quot;"/>
    <fringe-factor value="5"/>
    <seed value="300"/>
    <min-distance value="120.0"/>
    <period value="2.0"/>
</configuration>
-->

<!-- generated on 2026-12-13T15:30:18.028967+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/root/.cache/detrive/sumo/grid3-aec75a153c8f.net.xml"/>
        <route-files value="/tmp/detrive-sumo-wzykt2h2/trips.xml"/>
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
        <route edges="A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1" depart="2.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="2" depart="4.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="3" depart="6.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="4" depart="8.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="5" depart="10.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="6" depart="12.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="7" depart="14.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="8" depart="16.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="9" depart="18.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="10" depart="20.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="11" depart="22.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="12" depart="24.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="13" depart="26.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="14" depart="28.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="15" depart="30.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="16" depart="32.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="17" depart="34.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1"/>
    </vehicle>
    <vehicle id="18" depart="36.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="19" depart="38.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="20" depart="40.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="21" depart="42.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="22" depart="44.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="23" depart="46.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="24" depart="48.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="25" depart="50.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="26" depart="52.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="27" depart="54.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="28" depart="56.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="29" depart="58.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="30" depart="60.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="31" depart="62.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="32" depart="64.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="33" depart="66.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="34" depart="68.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="35" depart="70.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="36" depart="72.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="37" depart="74.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1"/>
    </vehicle>
    <vehicle id="38" depart="76.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="39" depart="78.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="40" depart="80.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="41" depart="82.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="42" depart="84.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="43" depart="86.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="44" depart="88.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="45" depart="90.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="46" depart="92.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="47" depart="94.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="48" depart="96.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="49" depart="98.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="50" depart="100.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="51" depart="102.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="52" depart="104.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0left0"/>
    </vehicle>
    <vehicle id="53" depart="106.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="54" depart="108.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="55" depart="110.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="56" depart="112.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="57" depart="114.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="58" depart="116.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="59" depart="118.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="60" depart="120.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="61" depart="122.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="62" depart="124.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0"/>
    </vehicle>
    <vehicle id="63" depart="126.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="64" depart="128.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="65" depart="130.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="66" depart="132.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="67" depart="134.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="68" depart="136.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="69" depart="138.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="70" depart="140.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="71" depart="142.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="72" depart="144.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="73" depart="146.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="74" depart="148.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="75" depart="150.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="76" depart="152.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="77" depart="154.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="78" depart="156.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="79" depart="158.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="80" depart="160.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="81" depart="162.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2"/>
    </vehicle>
    <vehicle id="82" depart="164.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="83" depart="166.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="84" depart="168.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="85" depart="170.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="86" depart="172.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="87" depart="174.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="88" depart="176.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="89" depart="178.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="90" depart="180.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="91" depart="182.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="92" depart="184.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="93" depart="186.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="94" depart="188.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="95" depart="190.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="96" depart="192.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="97" depart="194.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="98" depart="196.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="99" depart="198.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="100" depart="200.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="101" depart="202.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="102" depart="204.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="103" depart="206.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="104" depart="208.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="105" depart="210.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="106" depart="212.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="107" depart="214.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="108" depart="216.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="109" depart="218.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="110" depart="220.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="111" depart="222.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="112" depart="224.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="113" depart="226.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="114" depart="228.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="115" depart="230.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="116" depart="232.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="117" depart="234.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="118" depart="236.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="119" depart="238.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="120" depart="240.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="121" depart="242.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="122" depart="244.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="123" depart="246.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="124" depart="248.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="125" depart="250.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="126" depart="252.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="127" depart="254.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="128" depart="256.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="129" depart="258.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="130" depart="260.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="131" depart="262.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="132" depart="264.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="133" depart="266.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="134" depart="268.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="135" depart="270.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="136" depart="272.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="137" depart="274.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="138" depart="276.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="139" depart="278.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="140" depart="280.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1"/>
    </vehicle>
    <vehicle id="141" depart="282.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="142" depart="284.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="143" depart="286.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="144" depart="288.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="145" depart="290.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="146" depart="292.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="147" depart="294.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="148" depart="296.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="149" depart="298.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="150" depart="300.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="151" depart="302.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="152" depart="304.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="153" depart="306.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="154" depart="308.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="155" depart="310.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="156" depart="312.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="157" depart="314.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="158" depart="316.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="159" depart="318.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="160" depart="320.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="161" depart="322.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="162" depart="324.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="163" depart="326.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="164" depart="328.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="165" depart="330.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="166" depart="332.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="167" depart="334.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="168" depart="336.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="169" depart="338.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="170" depart="340.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="171" depart="342.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="172" depart="344.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="173" depart="346.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="174" depart="348.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="175" depart="350.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="176" depart="352.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="177" depart="354.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="178" depart="356.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="179" depart="358.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="180" depart="360.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="181" depart="362.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2"/>
    </vehicle>
    <vehicle id="182" depart="364.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="183" depart="366.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="184" depart="368.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="185" depart="370.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="186" depart="372.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="187" depart="374.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="188" depart="376.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="189" depart="378.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="190" depart="380.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="191" depart="382.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="192" depart="384.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="193" depart="386.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="194" depart="388.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1"/>
    </vehicle>
    <vehicle id="195" depart="390.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="196" depart="392.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="197" depart="394.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="198" depart="396.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="199" depart="398.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="200" depart="400.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="201" depart="402.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="202" depart="404.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="203" depart="406.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="204" depart="408.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="205" depart="410.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="206" depart="412.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="207" depart="414.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="208" depart="416.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="209" depart="418.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="210" depart="420.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="211" depart="422.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="212" depart="424.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="213" depart="426.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="214" depart="428.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="215" depart="430.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="216" depart="432.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="217" depart="434.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="218" depart="436.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="219" depart="438.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2top2"/>
    </vehicle>
    <vehicle id="220" depart="440.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="221" depart="442.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="222" depart="444.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="223" depart="446.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="224" depart="448.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="225" depart="450.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="226" depart="452.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="227" depart="454.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="228" depart="456.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="229" depart="458.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="230" depart="460.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="231" depart="462.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="232" depart="464.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="233" depart="466.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="234" depart="468.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0"/>
    </vehicle>
    <vehicle id="235" depart="470.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="236" depart="472.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="237" depart="474.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="238" depart="476.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="239" depart="478.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="240" depart="480.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="241" depart="482.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="242" depart="484.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="243" depart="486.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="244" depart="488.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="245" depart="490.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="246" depart="492.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="247" depart="494.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="248" depart="496.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="249" depart="498.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="250" depart="500.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="251" depart="502.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="252" depart="504.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="253" depart="506.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="254" depart="508.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="255" depart="510.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="256" depart="512.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="257" depart="514.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="258" depart="516.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="259" depart="518.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="260" depart="520.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="261" depart="522.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="262" depart="524.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="263" depart="526.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="264" depart="528.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="265" depart="530.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="266" depart="532.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="267" depart="534.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="268" depart="536.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="269" depart="538.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="270" depart="540.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="271" depart="542.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="272" depart="544.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="273" depart="546.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="274" depart="548.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="275" depart="550.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="276" depart="552.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="277" depart="554.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="278" depart="556.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="279" depart="558.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="280" depart="560.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="281" depart="562.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="282" depart="564.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="283" depart="566.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="284" depart="568.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="285" depart="570.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="286" depart="572.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="287" depart="574.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="288" depart="576.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="289" depart="578.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0"/>
    </vehicle>
    <vehicle id="290" depart="580.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="291" depart="582.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="292" depart="584.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="293" depart="586.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="294" depart="588.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1"/>
    </vehicle>
    <vehicle id="295" depart="590.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="296" depart="592.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="297" depart="594.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="298" depart="596.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="299" depart="598.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="300" depart="600.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="301" depart="602.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0left0"/>
    </vehicle>
    <vehicle id="302" depart="604.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="303" depart="606.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="304" depart="608.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="305" depart="610.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="306" depart="612.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="307" depart="614.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="308" depart="616.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="309" depart="618.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="310" depart="620.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="311" depart="622.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="312" depart="624.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="313" depart="626.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="314" depart="628.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="315" depart="630.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="316" depart="632.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="317" depart="634.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="318" depart="636.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="319" depart="638.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="320" depart="640.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="321" depart="642.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="322" depart="644.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="323" depart="646.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="324" depart="648.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="325" depart="650.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="326" depart="652.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="327" depart="654.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="328" depart="656.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="329" depart="658.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="330" depart="660.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="331" depart="662.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="332" depart="664.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="333" depart="666.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="334" depart="668.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="335" depart="670.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="336" depart="672.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="337" depart="674.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="338" depart="676.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="339" depart="678.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="340" depart="680.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="341" depart="682.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="342" depart="684.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="343" depart="686.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2"/>
    </vehicle>
    <vehicle id="344" depart="688.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="345" depart="690.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="346" depart="692.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="347" depart="694.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="348" depart="696.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="349" depart="698.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="350" depart="700.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="351" depart="702.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="352" depart="704.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="353" depart="706.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="354" depart="708.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="355" depart="710.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="356" depart="712.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="357" depart="714.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="358" depart="716.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="359" depart="718.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="360" depart="720.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="361" depart="722.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="362" depart="724.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="363" depart="726.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="364" depart="728.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="365" depart="730.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="366" depart="732.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="367" depart="734.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="368" depart="736.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="369" depart="738.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0"/>
    </vehicle>
    <vehicle id="370" depart="740.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="371" depart="742.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="372" depart="744.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="373" depart="746.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="374" depart="748.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="375" depart="750.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="376" depart="752.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="377" depart="754.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="378" depart="756.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="379" depart="758.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="380" depart="760.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="381" depart="762.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="382" depart="764.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="383" depart="766.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="384" depart="768.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="385" depart="770.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="386" depart="772.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="387" depart="774.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="388" depart="776.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="389" depart="778.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="390" depart="780.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0"/>
    </vehicle>
    <vehicle id="391" depart="782.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="392" depart="784.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1"/>
    </vehicle>
    <vehicle id="393" depart="786.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="394" depart="788.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="395" depart="790.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="396" depart="792.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="397" depart="794.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="398" depart="796.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="399" depart="798.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="400" depart="800.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="401" depart="802.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="402" depart="804.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="403" depart="806.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="404" depart="808.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="405" depart="810.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="406" depart="812.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="407" depart="814.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="408" depart="816.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="409" depart="818.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="410" depart="820.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="411" depart="822.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="412" depart="824.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="413" depart="826.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="414" depart="828.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="415" depart="830.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="416" depart="832.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="417" depart="834.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="418" depart="836.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="419" depart="838.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="420" depart="840.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="421" depart="842.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="422" depart="844.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0left0"/>
    </vehicle>
    <vehicle id="423" depart="846.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="424" depart="848.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="425" depart="850.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="426" depart="852.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="427" depart="854.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="428" depart="856.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0right0"/>
    </vehicle>
    <vehicle id="429" depart="858.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="430" depart="860.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="431" depart="862.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="432" depart="864.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="433" depart="866.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="434" depart="868.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="435" depart="870.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="436" depart="872.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="437" depart="874.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="438" depart="876.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="439" depart="878.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="440" depart="880.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="441" depart="882.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="442" depart="884.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="443" depart="886.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="444" depart="888.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="445" depart="890.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="446" depart="892.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="447" depart="894.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="448" depart="896.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="449" depart="898.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="450" depart="900.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="451" depart="902.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="452" depart="904.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="453" depart="906.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="454" depart="908.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="455" depart="910.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="456" depart="912.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="457" depart="914.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="458" depart="916.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="459" depart="918.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="460" depart="920.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="461" depart="922.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="462" depart="924.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="463" depart="926.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="464" depart="928.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="465" depart="930.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="466" depart="932.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="467" depart="934.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="468" depart="936.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0"/>
    </vehicle>
    <vehicle id="469" depart="938.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="470" depart="940.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="471" depart="942.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="472" depart="944.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="473" depart="946.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="474" depart="948.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="475" depart="950.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="476" depart="952.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0left0"/>
    </vehicle>
    <vehicle id="477" depart="954.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="478" depart="956.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="479" depart="958.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="480" depart="960.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="481" depart="962.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="482" depart="964.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="483" depart="966.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="484" depart="968.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="485" depart="970.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="486" depart="972.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="487" depart="974.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="488" depart="976.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="489" depart="978.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="490" depart="980.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="491" depart="982.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="492" depart="984.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="493" depart="986.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="494" depart="988.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="495" depart="990.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="496" depart="992.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="497" depart="994.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="498" depart="996.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="499" depart="998.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="500" depart="1000.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="501" depart="1002.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="502" depart="1004.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="503" depart="1006.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="504" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="505" depart="1010.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="506" depart="1012.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="507" depart="1014.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="508" depart="1016.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="509" depart="1018.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="510" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="511" depart="1022.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="512" depart="1024.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="513" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="514" depart="1028.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="515" depart="1030.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="516" depart="1032.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="517" depart="1034.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="518" depart="1036.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="519" depart="1038.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="520" depart="1040.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="521" depart="1042.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="522" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1"/>
    </vehicle>
    <vehicle id="523" depart="1046.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="524" depart="1048.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="525" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="526" depart="1052.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="527" depart="1054.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="528" depart="1056.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="529" depart="1058.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="530" depart="1060.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="531" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="532" depart="1064.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="533" depart="1066.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="534" depart="1068.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="535" depart="1070.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="536" depart="1072.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="537" depart="1074.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="538" depart="1076.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1left1"/>
    </vehicle>
    <vehicle id="539" depart="1078.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="540" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1"/>
    </vehicle>
    <vehicle id="541" depart="1082.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="542" depart="1084.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="543" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="544" depart="1088.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="545" depart="1090.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="546" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="547" depart="1094.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="548" depart="1096.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="549" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="550" depart="1100.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="551" depart="1102.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="552" depart="1104.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="553" depart="1106.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1"/>
    </vehicle>
    <vehicle id="554" depart="1108.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="555" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="556" depart="1112.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="557" depart="1114.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="558" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="559" depart="1118.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="560" depart="1120.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="561" depart="1122.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="562" depart="1124.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="563" depart="1126.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="564" depart="1128.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="565" depart="1130.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="566" depart="1132.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="567" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="568" depart="1136.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="569" depart="1138.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="570" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="571" depart="1142.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="572" depart="1144.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="573" depart="1146.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="574" depart="1148.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="575" depart="1150.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="576" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="577" depart="1154.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="578" depart="1156.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="579" depart="1158.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="580" depart="1160.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="581" depart="1162.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="582" depart="1164.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="583" depart="1166.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="584" depart="1168.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="585" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="586" depart="1172.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="587" depart="1174.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="588" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="589" depart="1178.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="590" depart="1180.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="591" depart="1182.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="592" depart="1184.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="593" depart="1186.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="594" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="595" depart="1190.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="596" depart="1192.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="597" depart="1194.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="598" depart="1196.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="599" depart="1198.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="600" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="601" depart="1202.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="602" depart="1204.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="603" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="604" depart="1208.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="605" depart="1210.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="606" depart="1212.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="607" depart="1214.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="608" depart="1216.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="609" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="610" depart="1220.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="611" depart="1222.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="612" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="613" depart="1226.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="614" depart="1228.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="615" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="616" depart="1232.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="617" depart="1234.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="618" depart="1236.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="619" depart="1238.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="620" depart="1240.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="621" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="622" depart="1244.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="623" depart="1246.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1"/>
    </vehicle>
    <vehicle id="624" depart="1248.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="625" depart="1250.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="626" depart="1252.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="627" depart="1254.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="628" depart="1256.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="629" depart="1258.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="630" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="631" depart="1262.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="632" depart="1264.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="633" depart="1266.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="634" depart="1268.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="635" depart="1270.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="636" depart="1272.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="637" depart="1274.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="638" depart="1276.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="639" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="640" depart="1280.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="641" depart="1282.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="642" depart="1284.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="643" depart="1286.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="644" depart="1288.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="645" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="646" depart="1292.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="647" depart="1294.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="648" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="649" depart="1298.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="650" depart="1300.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="651" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="652" depart="1304.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="653" depart="1306.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="654" depart="1308.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="655" depart="1310.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="656" depart="1312.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="657" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="658" depart="1316.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="659" depart="1318.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="660" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="661" depart="1322.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1"/>
    </vehicle>
    <vehicle id="662" depart="1324.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="663" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="664" depart="1328.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="665" depart="1330.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="666" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="667" depart="1334.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="668" depart="1336.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="669" depart="1338.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="670" depart="1340.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="671" depart="1342.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="672" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="673" depart="1346.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="674" depart="1348.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="675" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="676" depart="1352.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="677" depart="1354.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="678" depart="1356.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="679" depart="1358.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="680" depart="1360.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="681" depart="1362.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="682" depart="1364.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1right1"/>
    </vehicle>
    <vehicle id="683" depart="1366.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1"/>
    </vehicle>
    <vehicle id="684" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="685" depart="1370.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="686" depart="1372.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="687" depart="1374.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="688" depart="1376.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="689" depart="1378.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="690" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="691" depart="1382.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="692" depart="1384.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="693" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="694" depart="1388.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="695" depart="1390.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="696" depart="1392.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="697" depart="1394.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="698" depart="1396.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="699" depart="1398.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="700" depart="1400.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="701" depart="1402.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="702" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="703" depart="1406.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="704" depart="1408.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="705" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="706" depart="1412.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="707" depart="1414.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="708" depart="1416.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="709" depart="1418.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="710" depart="1420.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="711" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="712" depart="1424.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="713" depart="1426.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="714" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="715" depart="1430.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="716" depart="1432.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="717" depart="1434.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="718" depart="1436.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="719" depart="1438.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="720" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="721" depart="1442.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="722" depart="1444.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="723" depart="1446.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="724" depart="1448.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="725" depart="1450.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="726" depart="1452.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="727" depart="1454.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1"/>
    </vehicle>
    <vehicle id="728" depart="1456.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="729" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="730" depart="1460.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="731" depart="1462.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="732" depart="1464.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="733" depart="1466.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="734" depart="1468.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="735" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="736" depart="1472.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="737" depart="1474.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="738" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="739" depart="1478.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="740" depart="1480.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="741" depart="1482.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="742" depart="1484.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="743" depart="1486.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="744" depart="1488.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="745" depart="1490.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="746" depart="1492.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="747" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="748" depart="1496.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0"/>
    </vehicle>
    <vehicle id="749" depart="1498.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="750" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="751" depart="1502.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="752" depart="1504.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="753" depart="1506.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="754" depart="1508.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="755" depart="1510.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="756" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="757" depart="1514.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="758" depart="1516.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="759" depart="1518.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="760" depart="1520.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="761" depart="1522.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="762" depart="1524.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="763" depart="1526.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="764" depart="1528.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="765" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="766" depart="1532.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="767" depart="1534.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="768" depart="1536.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="769" depart="1538.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="770" depart="1540.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="771" depart="1542.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="772" depart="1544.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="773" depart="1546.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="774" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="775" depart="1550.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="776" depart="1552.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="777" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="778" depart="1556.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="779" depart="1558.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="780" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="781" depart="1562.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="782" depart="1564.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="783" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="784" depart="1568.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="785" depart="1570.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="786" depart="1572.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1"/>
    </vehicle>
    <vehicle id="787" depart="1574.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="788" depart="1576.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="789" depart="1578.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="790" depart="1580.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="791" depart="1582.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="792" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="793" depart="1586.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="794" depart="1588.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="795" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="796" depart="1592.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="797" depart="1594.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="798" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="799" depart="1598.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="800" depart="1600.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="801" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="802" depart="1604.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="803" depart="1606.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="804" depart="1608.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="805" depart="1610.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="806" depart="1612.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="807" depart="1614.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="808" depart="1616.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="809" depart="1618.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="810" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="811" depart="1622.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="812" depart="1624.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="813" depart="1626.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="814" depart="1628.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="815" depart="1630.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="816" depart="1632.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="817" depart="1634.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="818" depart="1636.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="819" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="820" depart="1640.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="821" depart="1642.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="822" depart="1644.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="823" depart="1646.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="824" depart="1648.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="825" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="826" depart="1652.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="827" depart="1654.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="828" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2"/>
    </vehicle>
    <vehicle id="829" depart="1658.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="830" depart="1660.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="831" depart="1662.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="832" depart="1664.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="833" depart="1666.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="834" depart="1668.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="835" depart="1670.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="836" depart="1672.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="837" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="838" depart="1676.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="839" depart="1678.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="840" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="841" depart="1682.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="842" depart="1684.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="843" depart="1686.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="844" depart="1688.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="845" depart="1690.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="846" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="847" depart="1694.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="848" depart="1696.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="849" depart="1698.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="850" depart="1700.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="851" depart="1702.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="852" depart="1704.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="853" depart="1706.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="854" depart="1708.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="855" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="856" depart="1712.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="857" depart="1714.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="858" depart="1716.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="859" depart="1718.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="860" depart="1720.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="861" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="862" depart="1724.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="863" depart="1726.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="864" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1"/>
    </vehicle>
    <vehicle id="865" depart="1730.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="866" depart="1732.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="867" depart="1734.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="868" depart="1736.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="869" depart="1738.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="870" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="871" depart="1742.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="872" depart="1744.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="873" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="874" depart="1748.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="875" depart="1750.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="876" depart="1752.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="877" depart="1754.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="878" depart="1756.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="879" depart="1758.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="880" depart="1760.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="881" depart="1762.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="882" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="883" depart="1766.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="884" depart="1768.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="885" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="886" depart="1772.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="887" depart="1774.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="888" depart="1776.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="889" depart="1778.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="890" depart="1780.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="891" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="892" depart="1784.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="893" depart="1786.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="894" depart="1788.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="895" depart="1790.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="896" depart="1792.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2top2"/>
    </vehicle>
    <vehicle id="897" depart="1794.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="898" depart="1796.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="899" depart="1798.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="900" depart="1800.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="901" depart="1802.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="902" depart="1804.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="903" depart="1806.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="904" depart="1808.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="905" depart="1810.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="906" depart="1812.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="907" depart="1814.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="908" depart="1816.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="909" depart="1818.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="910" depart="1820.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="911" depart="1822.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="912" depart="1824.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="913" depart="1826.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="914" depart="1828.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="915" depart="1830.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="916" depart="1832.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="917" depart="1834.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="918" depart="1836.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="919" depart="1838.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="920" depart="1840.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1B2"/>
    </vehicle>
    <vehicle id="921" depart="1842.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="922" depart="1844.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="923" depart="1846.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="924" depart="1848.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="925" depart="1850.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="926" depart="1852.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="927" depart="1854.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="928" depart="1856.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="929" depart="1858.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="930" depart="1860.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="931" depart="1862.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="932" depart="1864.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="933" depart="1866.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="934" depart="1868.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="935" depart="1870.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="936" depart="1872.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="937" depart="1874.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="938" depart="1876.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="939" depart="1878.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="940" depart="1880.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="941" depart="1882.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="942" depart="1884.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="943" depart="1886.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2top0"/>
    </vehicle>
    <vehicle id="944" depart="1888.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="945" depart="1890.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="946" depart="1892.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="947" depart="1894.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="948" depart="1896.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="949" depart="1898.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0right0"/>
    </vehicle>
    <vehicle id="950" depart="1900.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="951" depart="1902.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="952" depart="1904.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="953" depart="1906.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="954" depart="1908.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="955" depart="1910.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="956" depart="1912.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="957" depart="1914.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="958" depart="1916.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="959" depart="1918.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="960" depart="1920.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="961" depart="1922.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="962" depart="1924.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="963" depart="1926.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="964" depart="1928.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="965" depart="1930.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="966" depart="1932.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="967" depart="1934.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="968" depart="1936.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="969" depart="1938.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="970" depart="1940.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="971" depart="1942.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="972" depart="1944.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="973" depart="1946.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="974" depart="1948.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="975" depart="1950.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="976" depart="1952.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="977" depart="1954.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="978" depart="1956.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="979" depart="1958.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="980" depart="1960.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="981" depart="1962.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="982" depart="1964.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0"/>
    </vehicle>
    <vehicle id="983" depart="1966.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="984" depart="1968.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="985" depart="1970.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="986" depart="1972.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="987" depart="1974.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="988" depart="1976.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="989" depart="1978.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="990" depart="1980.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="991" depart="1982.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="992" depart="1984.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="993" depart="1986.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="994" depart="1988.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="995" depart="1990.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="996" depart="1992.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="997" depart="1994.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="998" depart="1996.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="999" depart="1998.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1000" depart="2000.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1001" depart="2002.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="1002" depart="2004.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1003" depart="2006.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1004" depart="2008.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1005" depart="2010.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1006" depart="2012.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1007" depart="2014.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1008" depart="2016.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="1009" depart="2018.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1010" depart="2020.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1011" depart="2022.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1012" depart="2024.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1013" depart="2026.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1014" depart="2028.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1015" depart="2030.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1016" depart="2032.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1017" depart="2034.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1018" depart="2036.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1019" depart="2038.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1020" depart="2040.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1021" depart="2042.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1022" depart="2044.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1023" depart="2046.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1024" depart="2048.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1025" depart="2050.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1026" depart="2052.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1027" depart="2054.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="1028" depart="2056.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2"/>
    </vehicle>
    <vehicle id="1029" depart="2058.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1030" depart="2060.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1031" depart="2062.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1032" depart="2064.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1033" depart="2066.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1034" depart="2068.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1035" depart="2070.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1036" depart="2072.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1037" depart="2074.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1038" depart="2076.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="1039" depart="2078.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1040" depart="2080.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1041" depart="2082.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1042" depart="2084.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1043" depart="2086.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1044" depart="2088.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1045" depart="2090.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1046" depart="2092.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1047" depart="2094.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1048" depart="2096.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1049" depart="2098.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1050" depart="2100.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1051" depart="2102.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1052" depart="2104.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1053" depart="2106.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1054" depart="2108.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1055" depart="2110.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1056" depart="2112.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1057" depart="2114.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1058" depart="2116.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1059" depart="2118.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1060" depart="2120.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1061" depart="2122.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1062" depart="2124.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1063" depart="2126.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1064" depart="2128.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1065" depart="2130.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1066" depart="2132.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1067" depart="2134.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1068" depart="2136.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1069" depart="2138.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="1070" depart="2140.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1071" depart="2142.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1072" depart="2144.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="1073" depart="2146.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1074" depart="2148.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1075" depart="2150.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1076" depart="2152.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1077" depart="2154.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1078" depart="2156.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1079" depart="2158.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1080" depart="2160.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1081" depart="2162.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1082" depart="2164.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1083" depart="2166.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1084" depart="2168.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1085" depart="2170.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1086" depart="2172.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1087" depart="2174.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="1088" depart="2176.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1089" depart="2178.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1090" depart="2180.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1091" depart="2182.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1092" depart="2184.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1093" depart="2186.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1094" depart="2188.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1095" depart="2190.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1096" depart="2192.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1097" depart="2194.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1098" depart="2196.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1099" depart="2198.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1100" depart="2200.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1101" depart="2202.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2"/>
    </vehicle>
    <vehicle id="1102" depart="2204.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1103" depart="2206.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1104" depart="2208.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1105" depart="2210.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1106" depart="2212.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1107" depart="2214.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1108" depart="2216.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1109" depart="2218.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1110" depart="2220.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1111" depart="2222.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1112" depart="2224.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1113" depart="2226.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1114" depart="2228.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1115" depart="2230.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1116" depart="2232.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1117" depart="2234.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="1118" depart="2236.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1119" depart="2238.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1120" depart="2240.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="1121" depart="2242.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1122" depart="2244.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1123" depart="2246.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1124" depart="2248.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1125" depart="2250.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1126" depart="2252.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1127" depart="2254.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="1128" depart="2256.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1129" depart="2258.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1130" depart="2260.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1131" depart="2262.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1132" depart="2264.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1133" depart="2266.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1134" depart="2268.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1135" depart="2270.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1136" depart="2272.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1137" depart="2274.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1138" depart="2276.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1139" depart="2278.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1140" depart="2280.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1141" depart="2282.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1142" depart="2284.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1143" depart="2286.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1144" depart="2288.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1145" depart="2290.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1146" depart="2292.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1147" depart="2294.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1148" depart="2296.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1149" depart="2298.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="1150" depart="2300.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1151" depart="2302.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1152" depart="2304.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1153" depart="2306.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1154" depart="2308.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1155" depart="2310.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1156" depart="2312.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1157" depart="2314.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1158" depart="2316.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1159" depart="2318.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1160" depart="2320.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1161" depart="2322.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1162" depart="2324.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="1163" depart="2326.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1164" depart="2328.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1165" depart="2330.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1166" depart="2332.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1167" depart="2334.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1168" depart="2336.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1169" depart="2338.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1170" depart="2340.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1171" depart="2342.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1172" depart="2344.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1173" depart="2346.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1174" depart="2348.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1175" depart="2350.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1176" depart="2352.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1177" depart="2354.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1178" depart="2356.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="1179" depart="2358.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1180" depart="2360.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1181" depart="2362.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1182" depart="2364.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1183" depart="2366.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1184" depart="2368.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1185" depart="2370.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1186" depart="2372.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1187" depart="2374.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="1188" depart="2376.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1189" depart="2378.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1190" depart="2380.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1191" depart="2382.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1192" depart="2384.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1193" depart="2386.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1194" depart="2388.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1195" depart="2390.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1196" depart="2392.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1197" depart="2394.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1198" depart="2396.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2B1"/>
    </vehicle>
    <vehicle id="1199" depart="2398.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1200" depart="2400.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1201" depart="2402.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1202" depart="2404.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1203" depart="2406.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1204" depart="2408.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1205" depart="2410.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1206" depart="2412.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1207" depart="2414.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1208" depart="2416.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1209" depart="2418.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1210" depart="2420.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1211" depart="2422.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1212" depart="2424.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="1213" depart="2426.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1214" depart="2428.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1215" depart="2430.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1216" depart="2432.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1217" depart="2434.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1218" depart="2436.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1219" depart="2438.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="1220" depart="2440.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1221" depart="2442.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1222" depart="2444.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="1223" depart="2446.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="1224" depart="2448.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1225" depart="2450.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1226" depart="2452.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1227" depart="2454.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1228" depart="2456.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1229" depart="2458.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1230" depart="2460.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1231" depart="2462.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1232" depart="2464.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1233" depart="2466.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="1234" depart="2468.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1235" depart="2470.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1236" depart="2472.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1237" depart="2474.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1238" depart="2476.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1239" depart="2478.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1240" depart="2480.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1241" depart="2482.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1242" depart="2484.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1243" depart="2486.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1244" depart="2488.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1245" depart="2490.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1246" depart="2492.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1247" depart="2494.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1248" depart="2496.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1249" depart="2498.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1250" depart="2500.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1251" depart="2502.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="1252" depart="2504.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1253" depart="2506.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1254" depart="2508.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1255" depart="2510.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0"/>
    </vehicle>
    <vehicle id="1256" depart="2512.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1257" depart="2514.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="1258" depart="2516.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1"/>
    </vehicle>
    <vehicle id="1259" depart="2518.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1260" depart="2520.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1261" depart="2522.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1262" depart="2524.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1263" depart="2526.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1264" depart="2528.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1265" depart="2530.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1266" depart="2532.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="1267" depart="2534.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1268" depart="2536.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="1269" depart="2538.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="1270" depart="2540.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1271" depart="2542.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1272" depart="2544.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1273" depart="2546.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1274" depart="2548.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1275" depart="2550.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1276" depart="2552.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1277" depart="2554.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1278" depart="2556.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1279" depart="2558.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1280" depart="2560.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1281" depart="2562.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1282" depart="2564.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1283" depart="2566.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1284" depart="2568.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1285" depart="2570.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1B1 B1B0"/>
    </vehicle>
    <vehicle id="1286" depart="2572.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="1287" depart="2574.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1288" depart="2576.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1289" depart="2578.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1290" depart="2580.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="1291" depart="2582.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1292" depart="2584.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1293" depart="2586.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1294" depart="2588.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1295" depart="2590.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1296" depart="2592.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1297" depart="2594.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1298" depart="2596.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="1299" depart="2598.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1300" depart="2600.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1301" depart="2602.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1302" depart="2604.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1303" depart="2606.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1B1 B1B0"/>
    </vehicle>
    <vehicle id="1304" depart="2608.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1305" depart="2610.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1306" depart="2612.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1307" depart="2614.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1308" depart="2616.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1309" depart="2618.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="1310" depart="2620.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1311" depart="2622.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1312" depart="2624.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1313" depart="2626.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1314" depart="2628.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1315" depart="2630.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1316" depart="2632.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1317" depart="2634.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1318" depart="2636.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1319" depart="2638.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1320" depart="2640.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1321" depart="2642.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1322" depart="2644.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2"/>
    </vehicle>
    <vehicle id="1323" depart="2646.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1324" depart="2648.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1325" depart="2650.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1326" depart="2652.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1327" depart="2654.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1328" depart="2656.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1329" depart="2658.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1330" depart="2660.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1331" depart="2662.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1332" depart="2664.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1333" depart="2666.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1334" depart="2668.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1335" depart="2670.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1336" depart="2672.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="1337" depart="2674.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1338" depart="2676.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1339" depart="2678.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1340" depart="2680.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1341" depart="2682.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1342" depart="2684.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1343" depart="2686.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1344" depart="2688.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1345" depart="2690.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1346" depart="2692.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1347" depart="2694.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1348" depart="2696.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1349" depart="2698.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1350" depart="2700.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1351" depart="2702.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1352" depart="2704.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1"/>
    </vehicle>
    <vehicle id="1353" depart="2706.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1354" depart="2708.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1355" depart="2710.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1356" depart="2712.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1357" depart="2714.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1358" depart="2716.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1359" depart="2718.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1360" depart="2720.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="1361" depart="2722.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1362" depart="2724.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="1363" depart="2726.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1364" depart="2728.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1365" depart="2730.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1366" depart="2732.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1367" depart="2734.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1368" depart="2736.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1369" depart="2738.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1370" depart="2740.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1371" depart="2742.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1372" depart="2744.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1373" depart="2746.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1374" depart="2748.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1375" depart="2750.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1376" depart="2752.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1377" depart="2754.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1378" depart="2756.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1379" depart="2758.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="1380" depart="2760.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1381" depart="2762.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1382" depart="2764.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1383" depart="2766.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1384" depart="2768.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1385" depart="2770.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="1386" depart="2772.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1387" depart="2774.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1388" depart="2776.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1389" depart="2778.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1390" depart="2780.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1391" depart="2782.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1392" depart="2784.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1393" depart="2786.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1394" depart="2788.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1395" depart="2790.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1396" depart="2792.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1397" depart="2794.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1398" depart="2796.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1399" depart="2798.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1400" depart="2800.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1401" depart="2802.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1402" depart="2804.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1403" depart="2806.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1404" depart="2808.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1405" depart="2810.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1406" depart="2812.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="1407" depart="2814.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1408" depart="2816.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1409" depart="2818.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1410" depart="2820.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1411" depart="2822.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1412" depart="2824.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1413" depart="2826.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2"/>
    </vehicle>
    <vehicle id="1414" depart="2828.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1415" depart="2830.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1416" depart="2832.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1417" depart="2834.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1418" depart="2836.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1419" depart="2838.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1420" depart="2840.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1421" depart="2842.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1422" depart="2844.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1423" depart="2846.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1424" depart="2848.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1425" depart="2850.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1426" depart="2852.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0C0 C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1427" depart="2854.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1428" depart="2856.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1429" depart="2858.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1430" depart="2860.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1431" depart="2862.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1432" depart="2864.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1433" depart="2866.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1434" depart="2868.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1435" depart="2870.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1436" depart="2872.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1437" depart="2874.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1438" depart="2876.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1439" depart="2878.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1440" depart="2880.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1441" depart="2882.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1442" depart="2884.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1443" depart="2886.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1444" depart="2888.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1445" depart="2890.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1446" depart="2892.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1447" depart="2894.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1448" depart="2896.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1449" depart="2898.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1450" depart="2900.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1451" depart="2902.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1452" depart="2904.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1453" depart="2906.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1454" depart="2908.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1455" depart="2910.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1456" depart="2912.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1457" depart="2914.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1458" depart="2916.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1459" depart="2918.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1460" depart="2920.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1461" depart="2922.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1462" depart="2924.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1463" depart="2926.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1464" depart="2928.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1465" depart="2930.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1466" depart="2932.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1467" depart="2934.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1468" depart="2936.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1469" depart="2938.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1470" depart="2940.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1471" depart="2942.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1472" depart="2944.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1473" depart="2946.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1474" depart="2948.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1475" depart="2950.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1476" depart="2952.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1477" depart="2954.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1478" depart="2956.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1479" depart="2958.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1480" depart="2960.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1481" depart="2962.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1482" depart="2964.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1483" depart="2966.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1484" depart="2968.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1485" depart="2970.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="1486" depart="2972.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1487" depart="2974.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1488" depart="2976.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0"/>
    </vehicle>
    <vehicle id="1489" depart="2978.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1490" depart="2980.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1491" depart="2982.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1"/>
    </vehicle>
    <vehicle id="1492" depart="2984.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1493" depart="2986.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1494" depart="2988.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1495" depart="2990.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1496" depart="2992.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1497" depart="2994.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1498" depart="2996.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1499" depart="2998.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1500" depart="3000.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C2 C2B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1501" depart="3002.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1502" depart="3004.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1503" depart="3006.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1504" depart="3008.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1505" depart="3010.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1506" depart="3012.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1507" depart="3014.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1508" depart="3016.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1509" depart="3018.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1510" depart="3020.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1511" depart="3022.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1512" depart="3024.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1513" depart="3026.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1514" depart="3028.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1515" depart="3030.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1516" depart="3032.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1"/>
    </vehicle>
    <vehicle id="1517" depart="3034.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1518" depart="3036.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1519" depart="3038.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1520" depart="3040.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="1521" depart="3042.00" departLane="best" departSpeed="max">
        <route edges="C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1522" depart="3044.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1523" depart="3046.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1524" depart="3048.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="1525" depart="3050.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1526" depart="3052.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1527" depart="3054.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1"/>
    </vehicle>
    <vehicle id="1528" depart="3056.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1529" depart="3058.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1530" depart="3060.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1A0 A0B0 B0B1"/>
    </vehicle>
    <vehicle id="1531" depart="3062.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1532" depart="3064.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1533" depart="3066.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1534" depart="3068.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1535" depart="3070.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1536" depart="3072.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1537" depart="3074.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1538" depart="3076.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1A1"/>
    </vehicle>
    <vehicle id="1539" depart="3078.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1540" depart="3080.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1541" depart="3082.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1542" depart="3084.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1543" depart="3086.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1544" depart="3088.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1545" depart="3090.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1546" depart="3092.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1547" depart="3094.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1548" depart="3096.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1549" depart="3098.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1550" depart="3100.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1551" depart="3102.00" departLane="best" departSpeed="max">
        <route edges="B1A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="1552" depart="3104.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1553" depart="3106.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1554" depart="3108.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1555" depart="3110.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1556" depart="3112.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1557" depart="3114.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1558" depart="3116.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1559" depart="3118.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2B1 B1C1"/>
    </vehicle>
    <vehicle id="1560" depart="3120.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1561" depart="3122.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1562" depart="3124.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1563" depart="3126.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1564" depart="3128.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1"/>
    </vehicle>
    <vehicle id="1565" depart="3130.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1566" depart="3132.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C0"/>
    </vehicle>
    <vehicle id="1567" depart="3134.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1568" depart="3136.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1569" depart="3138.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1570" depart="3140.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1571" depart="3142.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1572" depart="3144.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1B2 B2A2 A2A1"/>
    </vehicle>
    <vehicle id="1573" depart="3146.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1574" depart="3148.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1575" depart="3150.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1576" depart="3152.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1577" depart="3154.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1578" depart="3156.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1579" depart="3158.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1580" depart="3160.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="1581" depart="3162.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1582" depart="3164.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1583" depart="3166.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2"/>
    </vehicle>
    <vehicle id="1584" depart="3168.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1585" depart="3170.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1586" depart="3172.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0"/>
    </vehicle>
    <vehicle id="1587" depart="3174.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1588" depart="3176.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1589" depart="3178.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1590" depart="3180.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1591" depart="3182.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1592" depart="3184.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0"/>
    </vehicle>
    <vehicle id="1593" depart="3186.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1594" depart="3188.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1595" depart="3190.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B2 B2A2"/>
    </vehicle>
    <vehicle id="1596" depart="3192.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2C2 C2C1 C1B1 B1A1 A1A2"/>
    </vehicle>
    <vehicle id="1597" depart="3194.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1598" depart="3196.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1599" depart="3198.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1600" depart="3200.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1601" depart="3202.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1602" depart="3204.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1603" depart="3206.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1604" depart="3208.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1605" depart="3210.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1606" depart="3212.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2"/>
    </vehicle>
    <vehicle id="1607" depart="3214.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1608" depart="3216.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1609" depart="3218.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1610" depart="3220.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1611" depart="3222.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1612" depart="3224.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1613" depart="3226.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1614" depart="3228.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0B1"/>
    </vehicle>
    <vehicle id="1615" depart="3230.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2B1"/>
    </vehicle>
    <vehicle id="1616" depart="3232.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1617" depart="3234.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1618" depart="3236.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1619" depart="3238.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1620" depart="3240.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1621" depart="3242.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1622" depart="3244.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1623" depart="3246.00" departLane="best" departSpeed="max">
        <route edges="A0B0 B0B1 B1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1624" depart="3248.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1left1"/>
    </vehicle>
    <vehicle id="1625" depart="3250.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1626" depart="3252.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1627" depart="3254.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1628" depart="3256.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1629" depart="3258.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1630" depart="3260.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1631" depart="3262.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1632" depart="3264.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1633" depart="3266.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1634" depart="3268.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1635" depart="3270.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1636" depart="3272.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1637" depart="3274.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1638" depart="3276.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1639" depart="3278.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1left1"/>
    </vehicle>
    <vehicle id="1640" depart="3280.00" departLane="best" departSpeed="max">
        <route edges="B2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1641" depart="3282.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1642" depart="3284.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1643" depart="3286.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1644" depart="3288.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1"/>
    </vehicle>
    <vehicle id="1645" depart="3290.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1646" depart="3292.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1647" depart="3294.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1648" depart="3296.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1649" depart="3298.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1650" depart="3300.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1651" depart="3302.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1652" depart="3304.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1653" depart="3306.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2top0"/>
    </vehicle>
    <vehicle id="1654" depart="3308.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1655" depart="3310.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1656" depart="3312.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1657" depart="3314.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1658" depart="3316.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2A1 A1A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1659" depart="3318.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1660" depart="3320.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1661" depart="3322.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2B2"/>
    </vehicle>
    <vehicle id="1662" depart="3324.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B2"/>
    </vehicle>
    <vehicle id="1663" depart="3326.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C0 C0B0 B0A0"/>
    </vehicle>
    <vehicle id="1664" depart="3328.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1665" depart="3330.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1666" depart="3332.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1667" depart="3334.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0"/>
    </vehicle>
    <vehicle id="1668" depart="3336.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2top1"/>
    </vehicle>
    <vehicle id="1669" depart="3338.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2top2"/>
    </vehicle>
    <vehicle id="1670" depart="3340.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1671" depart="3342.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1672" depart="3344.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1673" depart="3346.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1674" depart="3348.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1675" depart="3350.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1676" depart="3352.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1677" depart="3354.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2B1 B1C1 C1C2"/>
    </vehicle>
    <vehicle id="1678" depart="3356.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1679" depart="3358.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1680" depart="3360.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1B1"/>
    </vehicle>
    <vehicle id="1681" depart="3362.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1682" depart="3364.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1683" depart="3366.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1684" depart="3368.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="1685" depart="3370.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1686" depart="3372.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1687" depart="3374.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1688" depart="3376.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1689" depart="3378.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1690" depart="3380.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2A2 A2A1 A1B1"/>
    </vehicle>
    <vehicle id="1691" depart="3382.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0C1 C1C2 C2right2"/>
    </vehicle>
    <vehicle id="1692" depart="3384.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1693" depart="3386.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1694" depart="3388.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1695" depart="3390.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1696" depart="3392.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0A1"/>
    </vehicle>
    <vehicle id="1697" depart="3394.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2B2 B2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1698" depart="3396.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1699" depart="3398.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1700" depart="3400.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2"/>
    </vehicle>
    <vehicle id="1701" depart="3402.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1B1 B1C1 C1C0 C0B0"/>
    </vehicle>
    <vehicle id="1702" depart="3404.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1703" depart="3406.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="1704" depart="3408.00" departLane="best" departSpeed="max">
        <route edges="B0C0 C0C1 C1B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1705" depart="3410.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1706" depart="3412.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1707" depart="3414.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1708" depart="3416.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1709" depart="3418.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1B2 B2top1"/>
    </vehicle>
    <vehicle id="1710" depart="3420.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1711" depart="3422.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1712" depart="3424.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1713" depart="3426.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1714" depart="3428.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1715" depart="3430.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1716" depart="3432.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0left0"/>
    </vehicle>
    <vehicle id="1717" depart="3434.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1718" depart="3436.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1719" depart="3438.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C0B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1720" depart="3440.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1721" depart="3442.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1722" depart="3444.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1723" depart="3446.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1724" depart="3448.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1725" depart="3450.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1726" depart="3452.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1727" depart="3454.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1728" depart="3456.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1729" depart="3458.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1730" depart="3460.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1731" depart="3462.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1732" depart="3464.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A0B0 B0C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1733" depart="3466.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1734" depart="3468.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2top1"/>
    </vehicle>
    <vehicle id="1735" depart="3470.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1"/>
    </vehicle>
    <vehicle id="1736" depart="3472.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1 C1C2 C2B2"/>
    </vehicle>
    <vehicle id="1737" depart="3474.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1738" depart="3476.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1739" depart="3478.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1740" depart="3480.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1741" depart="3482.00" departLane="best" departSpeed="max">
        <route edges="left2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1742" depart="3484.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1right1"/>
    </vehicle>
    <vehicle id="1743" depart="3486.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1B1 B1C1"/>
    </vehicle>
    <vehicle id="1744" depart="3488.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1"/>
    </vehicle>
    <vehicle id="1745" depart="3490.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1746" depart="3492.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1747" depart="3494.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1748" depart="3496.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1749" depart="3498.00" departLane="best" departSpeed="max">
        <route edges="C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1750" depart="3500.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1751" depart="3502.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1752" depart="3504.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1753" depart="3506.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2left2"/>
    </vehicle>
    <vehicle id="1754" depart="3508.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1755" depart="3510.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1756" depart="3512.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0C1 C1right1"/>
    </vehicle>
    <vehicle id="1757" depart="3514.00" departLane="best" departSpeed="max">
        <route edges="B2C2 C2C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1758" depart="3516.00" departLane="best" departSpeed="max">
        <route edges="B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1759" depart="3518.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1760" depart="3520.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1761" depart="3522.00" departLane="best" departSpeed="max">
        <route edges="A1B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1762" depart="3524.00" departLane="best" departSpeed="max">
        <route edges="right1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1763" depart="3526.00" departLane="best" departSpeed="max">
        <route edges="C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1764" depart="3528.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1765" depart="3530.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1766" depart="3532.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1B1 B1A1 A1A0"/>
    </vehicle>
    <vehicle id="1767" depart="3534.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0C1"/>
    </vehicle>
    <vehicle id="1768" depart="3536.00" departLane="best" departSpeed="max">
        <route edges="A2B2 B2B1 B1B0"/>
    </vehicle>
    <vehicle id="1769" depart="3538.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C1B1 B1A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1770" depart="3540.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0B0 B0C0 C0C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1771" depart="3542.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 C0B0 B0B1 B1B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1772" depart="3544.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0left0"/>
    </vehicle>
    <vehicle id="1773" depart="3546.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2B1 B1B0 B0C0"/>
    </vehicle>
    <vehicle id="1774" depart="3548.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1775" depart="3550.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1776" depart="3552.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1777" depart="3554.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1778" depart="3556.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1 C1right1"/>
    </vehicle>
    <vehicle id="1779" depart="3558.00" departLane="best" departSpeed="max">
        <route edges="left0A0 A0A1 A1A2"/>
    </vehicle>
    <vehicle id="1780" depart="3560.00" departLane="best" departSpeed="max">
        <route edges="B1C1 C1C0 C0B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1781" depart="3562.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1A2 A2B2 B2C2 C2right2"/>
    </vehicle>
    <vehicle id="1782" depart="3564.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0A1 A1A2 A2left2"/>
    </vehicle>
    <vehicle id="1783" depart="3566.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B0A0"/>
    </vehicle>
    <vehicle id="1784" depart="3568.00" departLane="best" departSpeed="max">
        <route edges="top0A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1785" depart="3570.00" departLane="best" departSpeed="max">
        <route edges="top2C2 C2C1 C1C0 C0bottom2"/>
    </vehicle>
    <vehicle id="1786" depart="3572.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A2B2 B2B1 B1B0 B0bottom1"/>
    </vehicle>
    <vehicle id="1787" depart="3574.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A1B1 B1C1 C1C2 C2top2"/>
    </vehicle>
    <vehicle id="1788" depart="3576.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0B1 B1C1"/>
    </vehicle>
    <vehicle id="1789" depart="3578.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1790" depart="3580.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2C1 C1B1"/>
    </vehicle>
    <vehicle id="1791" depart="3582.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B1A1 A1left1"/>
    </vehicle>
    <vehicle id="1792" depart="3584.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A1A2 A2top0"/>
    </vehicle>
    <vehicle id="1793" depart="3586.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0B1 B1A1 A1A0 A0B0"/>
    </vehicle>
    <vehicle id="1794" depart="3588.00" departLane="best" departSpeed="max">
        <route edges="top1B2 B2B1 B1B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1795" depart="3590.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 A0A1 A1A2 A2B2 B2C2 C2C1"/>
    </vehicle>
    <vehicle id="1796" depart="3592.00" departLane="best" departSpeed="max">
        <route edges="right0C0 C0B0 B0A0 A0bottom0"/>
    </vehicle>
    <vehicle id="1797" depart="3594.00" departLane="best" departSpeed="max">
        <route edges="left1A1 A1B1 B1C1 C1C0 C0right0"/>
    </vehicle>
    <vehicle id="1798" depart="3596.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 B0C0 C0right0"/>
    </vehicle>
    <vehicle id="1799" depart="3598.00" departLane="best" departSpeed="max">
        <route edges="right2C2 C2B2 B2A2 A2A1 A1A0 A0bottom0"/>
    </vehicle>
</routes>
