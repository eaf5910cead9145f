<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-19 19:54:32.405713 by Eclipse SUMO randomTrips.py v1.28.0
<configuration>
    <net-file value="/tmp/pytest-of-root/pytest-10/test_a_random_scenario_is_a_co0/again/random-11/random-11.net.xml"/>
    <output-trip-file value="/tmp/pytest-of-root/pytest-10/test_a_random_scenario_is_a_co0/again/random-11/random-11.trips.xml"/>
    <fringe-factor value="5"/>
    <seed value="11"/>
    <min-distance value="400.0"/>
    <period value="6.0"/>
</configuration>
-->

<!-- generated on 2026-12-19T19:54:32.378592+00:00 by Eclipse SUMO duarouter 1.28.0
<duarouterConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/duarouterConfiguration.xsd">

    <input>
        <net-file value="/tmp/pytest-of-root/pytest-10/test_a_random_scenario_is_a_co0/again/random-11/random-11.net.xml"/>
        <route-files value="/tmp/pytest-of-root/pytest-10/test_a_random_scenario_is_a_co0/again/random-11/random-11.trips.xml"/>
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
    <vehicle id="0" depart="0.00">
        <route edges="22 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="1" depart="6.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="2" depart="12.00">
        <route edges="-19 5 28"/>
    </vehicle>
    <vehicle id="3" depart="18.00">
        <route edges="5 22 85"/>
    </vehicle>
    <vehicle id="4" depart="24.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="5" depart="30.00">
        <route edges="-5 3 51"/>
    </vehicle>
    <vehicle id="6" depart="36.00">
        <route edges="-45 -19 3 51"/>
    </vehicle>
    <vehicle id="7" depart="42.00">
        <route edges="7 -7 5 22 85"/>
    </vehicle>
    <vehicle id="8" depart="48.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="9" depart="54.00">
        <route edges="-31 -7 5 28"/>
    </vehicle>
    <vehicle id="10" depart="60.00">
        <route edges="-31 -7 5 -5"/>
    </vehicle>
    <vehicle id="11" depart="66.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="12" depart="72.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="13" depart="78.00">
        <route edges="3 -3 5 22 65"/>
    </vehicle>
    <vehicle id="14" depart="84.00">
        <route edges="-103 -22 -5 19"/>
    </vehicle>
    <vehicle id="15" depart="90.00">
        <route edges="5 -5 7 31"/>
    </vehicle>
    <vehicle id="16" depart="96.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="17" depart="102.00">
        <route edges="-103 -22 -5 7 29"/>
    </vehicle>
    <vehicle id="18" depart="108.00">
        <route edges="-7 5 22 103"/>
    </vehicle>
    <vehicle id="19" depart="114.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="20" depart="120.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="21" depart="126.00">
        <route edges="-22 -5 7 31"/>
    </vehicle>
    <vehicle id="22" depart="132.00">
        <route edges="-29 -7 5 28"/>
    </vehicle>
    <vehicle id="23" depart="138.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="24" depart="144.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="25" depart="150.00">
        <route edges="-19 5 22 85"/>
    </vehicle>
    <vehicle id="26" depart="156.00">
        <route edges="-29 -7 5 28"/>
    </vehicle>
    <vehicle id="27" depart="162.00">
        <route edges="-31 -7 5 -5"/>
    </vehicle>
    <vehicle id="28" depart="168.00">
        <route edges="-51 -3 5 22 65"/>
    </vehicle>
    <vehicle id="29" depart="174.00">
        <route edges="19 -19 5 22 65"/>
    </vehicle>
    <vehicle id="30" depart="180.00">
        <route edges="-31 -7 5 22 103"/>
    </vehicle>
    <vehicle id="31" depart="186.00">
        <route edges="-28 22 85"/>
    </vehicle>
    <vehicle id="32" depart="192.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="33" depart="198.00">
        <route edges="-51 -3 5 28"/>
    </vehicle>
    <vehicle id="34" depart="204.00">
        <route edges="-51 -3 5 22 65"/>
    </vehicle>
    <vehicle id="35" depart="210.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="36" depart="216.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="37" depart="222.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="38" depart="228.00">
        <route edges="-103 -22 -5 7"/>
    </vehicle>
    <vehicle id="39" depart="234.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="40" depart="240.00">
        <route edges="-103 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="41" depart="246.00">
        <route edges="-45 -19 3 63"/>
    </vehicle>
    <vehicle id="42" depart="252.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="43" depart="258.00">
        <route edges="-65 -22 -5 7"/>
    </vehicle>
    <vehicle id="44" depart="264.00">
        <route edges="-65 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="45" depart="270.00">
        <route edges="-7 5 22 85"/>
    </vehicle>
    <vehicle id="46" depart="276.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="47" depart="282.00">
        <route edges="19 -19 5 22 65"/>
    </vehicle>
    <vehicle id="48" depart="288.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="49" depart="294.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="50" depart="300.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="51" depart="306.00">
        <route edges="-103 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="52" depart="312.00">
        <route edges="7 -7 5 22 65"/>
    </vehicle>
    <vehicle id="53" depart="318.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="54" depart="324.00">
        <route edges="-103 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="55" depart="330.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="56" depart="336.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="57" depart="342.00">
        <route edges="-31 29 -19"/>
    </vehicle>
    <vehicle id="58" depart="348.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="59" depart="354.00">
        <route edges="-7 5 22 85"/>
    </vehicle>
    <vehicle id="60" depart="360.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="61" depart="366.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="62" depart="372.00">
        <route edges="-31 -7 5 22 103"/>
    </vehicle>
    <vehicle id="63" depart="378.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="64" depart="384.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="65" depart="390.00">
        <route edges="-85 -22 -5 19 -29"/>
    </vehicle>
    <vehicle id="66" depart="396.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="67" depart="402.00">
        <route edges="-85 -22 28"/>
    </vehicle>
    <vehicle id="68" depart="408.00">
        <route edges="-28 -5 19 -29"/>
    </vehicle>
    <vehicle id="69" depart="414.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="70" depart="420.00">
        <route edges="-63 -3 19"/>
    </vehicle>
    <vehicle id="71" depart="426.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="72" depart="432.00">
        <route edges="-31 -7 3"/>
    </vehicle>
    <vehicle id="73" depart="438.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="74" depart="444.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="75" depart="450.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="76" depart="456.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="77" depart="462.00">
        <route edges="29 39"/>
    </vehicle>
    <vehicle id="78" depart="468.00">
        <route edges="-63 -3 19"/>
    </vehicle>
    <vehicle id="79" depart="474.00">
        <route edges="5 22 85"/>
    </vehicle>
    <vehicle id="80" depart="480.00">
        <route edges="-85 -22 -5 3"/>
    </vehicle>
    <vehicle id="81" depart="486.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="82" depart="492.00">
        <route edges="-85 -22 -5 3 -3"/>
    </vehicle>
    <vehicle id="83" depart="498.00">
        <route edges="-7 5 22 103"/>
    </vehicle>
    <vehicle id="84" depart="504.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="85" depart="510.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="86" depart="516.00">
        <route edges="29 39"/>
    </vehicle>
    <vehicle id="87" depart="522.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="88" depart="528.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="89" depart="534.00">
        <route edges="-85 -22 -5 7"/>
    </vehicle>
    <vehicle id="90" depart="540.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="91" depart="546.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="92" depart="552.00">
        <route edges="-51 -3 5 22 -22"/>
    </vehicle>
    <vehicle id="93" depart="558.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="94" depart="564.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="95" depart="570.00">
        <route edges="3 -3 5 22 85"/>
    </vehicle>
    <vehicle id="96" depart="576.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="97" depart="582.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="98" depart="588.00">
        <route edges="-85 -22 -5 7"/>
    </vehicle>
    <vehicle id="99" depart="594.00">
        <route edges="-63 -3 7 29"/>
    </vehicle>
    <vehicle id="100" depart="600.00">
        <route edges="-39 -19 5"/>
    </vehicle>
    <vehicle id="101" depart="606.00">
        <route edges="-19 3 63"/>
    </vehicle>
    <vehicle id="102" depart="612.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="103" depart="618.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="104" depart="624.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="105" depart="630.00">
        <route edges="-85 -22 28"/>
    </vehicle>
    <vehicle id="106" depart="636.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="107" depart="642.00">
        <route edges="-29 -7 5 22 85"/>
    </vehicle>
    <vehicle id="108" depart="648.00">
        <route edges="-31 -7"/>
    </vehicle>
    <vehicle id="109" depart="654.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="110" depart="660.00">
        <route edges="-7 5 22 103"/>
    </vehicle>
    <vehicle id="111" depart="666.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="112" depart="672.00">
        <route edges="-103 -22 -5 19"/>
    </vehicle>
    <vehicle id="113" depart="678.00">
        <route edges="-45 -19 3 63"/>
    </vehicle>
    <vehicle id="114" depart="684.00">
        <route edges="-45 -19 3 51"/>
    </vehicle>
    <vehicle id="115" depart="690.00">
        <route edges="-22 -5 19 -29"/>
    </vehicle>
    <vehicle id="116" depart="696.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="117" depart="702.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="118" depart="708.00">
        <route edges="-28 -5 19"/>
    </vehicle>
    <vehicle id="119" depart="714.00">
        <route edges="-45 -19 3 63"/>
    </vehicle>
    <vehicle id="120" depart="720.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="121" depart="726.00">
        <route edges="-5 7 31"/>
    </vehicle>
    <vehicle id="122" depart="732.00">
        <route edges="-63 -3 5 22 65"/>
    </vehicle>
    <vehicle id="123" depart="738.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="124" depart="744.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="125" depart="750.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="126" depart="756.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="127" depart="762.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="128" depart="768.00">
        <route edges="-65 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="129" depart="774.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="130" depart="780.00">
        <route edges="19 -19 5 22 65"/>
    </vehicle>
    <vehicle id="131" depart="786.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="132" depart="792.00">
        <route edges="-65 -22 -5"/>
    </vehicle>
    <vehicle id="133" depart="798.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="134" depart="804.00">
        <route edges="-3 5 22 85"/>
    </vehicle>
    <vehicle id="135" depart="810.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="136" depart="816.00">
        <route edges="-103 -22 -5 19"/>
    </vehicle>
    <vehicle id="137" depart="822.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="138" depart="828.00">
        <route edges="-85 -22 -5"/>
    </vehicle>
    <vehicle id="139" depart="834.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="140" depart="840.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="141" depart="846.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="142" depart="852.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="143" depart="858.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="144" depart="864.00">
        <route edges="-31 29 -19"/>
    </vehicle>
    <vehicle id="145" depart="870.00">
        <route edges="-39 -19 7"/>
    </vehicle>
    <vehicle id="146" depart="876.00">
        <route edges="-65 -22 -5 19 -29"/>
    </vehicle>
    <vehicle id="147" depart="882.00">
        <route edges="7 -7 5 22 85"/>
    </vehicle>
    <vehicle id="148" depart="888.00">
        <route edges="-103 -22 -5 7"/>
    </vehicle>
    <vehicle id="149" depart="894.00">
        <route edges="5 22 65"/>
    </vehicle>
    <vehicle id="150" depart="900.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="151" depart="906.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="152" depart="912.00">
        <route edges="-28 -5 19 -29"/>
    </vehicle>
    <vehicle id="153" depart="918.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="154" depart="924.00">
        <route edges="-45 -19 3 51"/>
    </vehicle>
    <vehicle id="155" depart="930.00">
        <route edges="7 -7 5 22 85"/>
    </vehicle>
    <vehicle id="156" depart="936.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="157" depart="942.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="158" depart="948.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="159" depart="954.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="160" depart="960.00">
        <route edges="-103 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="161" depart="966.00">
        <route edges="-51 -3 5"/>
    </vehicle>
    <vehicle id="162" depart="972.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="163" depart="978.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="164" depart="984.00">
        <route edges="-31 29 45"/>
    </vehicle>
    <vehicle id="165" depart="990.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="166" depart="996.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="167" depart="1002.00">
        <route edges="-65 -22 -5"/>
    </vehicle>
    <vehicle id="168" depart="1008.00">
        <route edges="-65 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="169" depart="1014.00">
        <route edges="-31 -7 5 22 103"/>
    </vehicle>
    <vehicle id="170" depart="1020.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="171" depart="1026.00">
        <route edges="-39 -19 5 22 103"/>
    </vehicle>
    <vehicle id="172" depart="1032.00">
        <route edges="22 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="173" depart="1038.00">
        <route edges="-7 5 28"/>
    </vehicle>
    <vehicle id="174" depart="1044.00">
        <route edges="29 -19 5 22 65"/>
    </vehicle>
    <vehicle id="175" depart="1050.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="176" depart="1056.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="177" depart="1062.00">
        <route edges="-85 -22 28"/>
    </vehicle>
    <vehicle id="178" depart="1068.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="179" depart="1074.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="180" depart="1080.00">
        <route edges="-65 -22 -5 7"/>
    </vehicle>
    <vehicle id="181" depart="1086.00">
        <route edges="-103 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="182" depart="1092.00">
        <route edges="-29 -7 3 63"/>
    </vehicle>
    <vehicle id="183" depart="1098.00">
        <route edges="-39 -19 3"/>
    </vehicle>
    <vehicle id="184" depart="1104.00">
        <route edges="-65 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="185" depart="1110.00">
        <route edges="22 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="186" depart="1116.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="187" depart="1122.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="188" depart="1128.00">
        <route edges="-5 3 51"/>
    </vehicle>
    <vehicle id="189" depart="1134.00">
        <route edges="-39 -19 5 22 103"/>
    </vehicle>
    <vehicle id="190" depart="1140.00">
        <route edges="-39 -19 5 22 103"/>
    </vehicle>
    <vehicle id="191" depart="1146.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="192" depart="1152.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="193" depart="1158.00">
        <route edges="-22 -5 3 51"/>
    </vehicle>
    <vehicle id="194" depart="1164.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="195" depart="1170.00">
        <route edges="-51 -3 5 22"/>
    </vehicle>
    <vehicle id="196" depart="1176.00">
        <route edges="-31 29 45"/>
    </vehicle>
    <vehicle id="197" depart="1182.00">
        <route edges="-85 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="198" depart="1188.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="199" depart="1194.00">
        <route edges="-51 -3 5 22 85"/>
    </vehicle>
    <vehicle id="200" depart="1200.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="201" depart="1206.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="202" depart="1212.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="203" depart="1218.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="204" depart="1224.00">
        <route edges="-31 -7 5 28"/>
    </vehicle>
    <vehicle id="205" depart="1230.00">
        <route edges="-85 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="206" depart="1236.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="207" depart="1242.00">
        <route edges="-31 29 45"/>
    </vehicle>
    <vehicle id="208" depart="1248.00">
        <route edges="-65 -22 -5 7 -7"/>
    </vehicle>
    <vehicle id="209" depart="1254.00">
        <route edges="-85 -22 28"/>
    </vehicle>
    <vehicle id="210" depart="1260.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="211" depart="1266.00">
        <route edges="-85 -22 -5 19"/>
    </vehicle>
    <vehicle id="212" depart="1272.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="213" depart="1278.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="214" depart="1284.00">
        <route edges="-31 -7 5 28"/>
    </vehicle>
    <vehicle id="215" depart="1290.00">
        <route edges="-45 -19 3 51"/>
    </vehicle>
    <vehicle id="216" depart="1296.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="217" depart="1302.00">
        <route edges="-22 -5 7 31"/>
    </vehicle>
    <vehicle id="218" depart="1308.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="219" depart="1314.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="220" depart="1320.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="221" depart="1326.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="222" depart="1332.00">
        <route edges="-31 -7 3"/>
    </vehicle>
    <vehicle id="223" depart="1338.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="224" depart="1344.00">
        <route edges="-85 -22 -5 7 -7"/>
    </vehicle>
    <vehicle id="225" depart="1350.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="226" depart="1356.00">
        <route edges="22 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="227" depart="1362.00">
        <route edges="-5 3 51"/>
    </vehicle>
    <vehicle id="228" depart="1368.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="229" depart="1374.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="230" depart="1380.00">
        <route edges="-103 -22 -5 7 29"/>
    </vehicle>
    <vehicle id="231" depart="1386.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="232" depart="1392.00">
        <route edges="-22 -5 7 31"/>
    </vehicle>
    <vehicle id="233" depart="1398.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="234" depart="1404.00">
        <route edges="-28 22 85"/>
    </vehicle>
    <vehicle id="235" depart="1410.00">
        <route edges="-63 -3 19"/>
    </vehicle>
    <vehicle id="236" depart="1416.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="237" depart="1422.00">
        <route edges="-28 22 85"/>
    </vehicle>
    <vehicle id="238" depart="1428.00">
        <route edges="-28 -5 7"/>
    </vehicle>
    <vehicle id="239" depart="1434.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="240" depart="1440.00">
        <route edges="-51 -3 5 28"/>
    </vehicle>
    <vehicle id="241" depart="1446.00">
        <route edges="19 -19 5 22 85"/>
    </vehicle>
    <vehicle id="242" depart="1452.00">
        <route edges="7 -7 5 22 85"/>
    </vehicle>
    <vehicle id="243" depart="1458.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="244" depart="1464.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="245" depart="1470.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="246" depart="1476.00">
        <route edges="-63 -3 5 22 103"/>
    </vehicle>
    <vehicle id="247" depart="1482.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="248" depart="1488.00">
        <route edges="-65 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="249" depart="1494.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="250" depart="1500.00">
        <route edges="-5 19 39"/>
    </vehicle>
    <vehicle id="251" depart="1506.00">
        <route edges="-31 -7 3 -3"/>
    </vehicle>
    <vehicle id="252" depart="1512.00">
        <route edges="-65 -22 -5 7"/>
    </vehicle>
    <vehicle id="253" depart="1518.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="254" depart="1524.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="255" depart="1530.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="256" depart="1536.00">
        <route edges="-103 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="257" depart="1542.00">
        <route edges="19 -19 5 22 85"/>
    </vehicle>
    <vehicle id="258" depart="1548.00">
        <route edges="-63 -3 5 22 65"/>
    </vehicle>
    <vehicle id="259" depart="1554.00">
        <route edges="-45 -19 3 63"/>
    </vehicle>
    <vehicle id="260" depart="1560.00">
        <route edges="-29 -7 3 63"/>
    </vehicle>
    <vehicle id="261" depart="1566.00">
        <route edges="-19 3 63"/>
    </vehicle>
    <vehicle id="262" depart="1572.00">
        <route edges="-31 -7 3 -3"/>
    </vehicle>
    <vehicle id="263" depart="1578.00">
        <route edges="19 -19 5 22 65"/>
    </vehicle>
    <vehicle id="264" depart="1584.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="265" depart="1590.00">
        <route edges="-103 -22 -5 7"/>
    </vehicle>
    <vehicle id="266" depart="1596.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="267" depart="1602.00">
        <route edges="29 -19 5 22 85"/>
    </vehicle>
    <vehicle id="268" depart="1608.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="269" depart="1614.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="270" depart="1620.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="271" depart="1626.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="272" depart="1632.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="273" depart="1638.00">
        <route edges="19 -19 5 22 65"/>
    </vehicle>
    <vehicle id="274" depart="1644.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="275" depart="1650.00">
        <route edges="-29 -7 5 28"/>
    </vehicle>
    <vehicle id="276" depart="1656.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="277" depart="1662.00">
        <route edges="22 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="278" depart="1668.00">
        <route edges="-19 5 22 85"/>
    </vehicle>
    <vehicle id="279" depart="1674.00">
        <route edges="-51 -3 5 28"/>
    </vehicle>
    <vehicle id="280" depart="1680.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="281" depart="1686.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="282" depart="1692.00">
        <route edges="-31 29 45"/>
    </vehicle>
    <vehicle id="283" depart="1698.00">
        <route edges="-28 -5 7"/>
    </vehicle>
    <vehicle id="284" depart="1704.00">
        <route edges="-45 -19 3 63"/>
    </vehicle>
    <vehicle id="285" depart="1710.00">
        <route edges="-39 -19 5 22 85"/>
    </vehicle>
    <vehicle id="286" depart="1716.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="287" depart="1722.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="288" depart="1728.00">
        <route edges="-51 -3 5 28"/>
    </vehicle>
    <vehicle id="289" depart="1734.00">
        <route edges="-45 -19 3 63"/>
    </vehicle>
    <vehicle id="290" depart="1740.00">
        <route edges="-65 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="291" depart="1746.00">
        <route edges="-3 19 39"/>
    </vehicle>
    <vehicle id="292" depart="1752.00">
        <route edges="-51 -3 5 22 65"/>
    </vehicle>
    <vehicle id="293" depart="1758.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="294" depart="1764.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="295" depart="1770.00">
        <route edges="-103 -22 -5 7"/>
    </vehicle>
    <vehicle id="296" depart="1776.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="297" depart="1782.00">
        <route edges="-7 5 28"/>
    </vehicle>
    <vehicle id="298" depart="1788.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="299" depart="1794.00">
        <route edges="-31 29 45"/>
    </vehicle>
    <vehicle id="300" depart="1800.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="301" depart="1806.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="302" depart="1812.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="303" depart="1818.00">
        <route edges="-45 -19 3 63"/>
    </vehicle>
    <vehicle id="304" depart="1824.00">
        <route edges="-45 -19 3 63"/>
    </vehicle>
    <vehicle id="305" depart="1830.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="306" depart="1836.00">
        <route edges="-65 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="307" depart="1842.00">
        <route edges="-51 -3 5 28"/>
    </vehicle>
    <vehicle id="308" depart="1848.00">
        <route edges="-39 -19 3"/>
    </vehicle>
    <vehicle id="309" depart="1854.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="310" depart="1860.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="311" depart="1866.00">
        <route edges="-85 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="312" depart="1872.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="313" depart="1878.00">
        <route edges="-28 -5 19"/>
    </vehicle>
    <vehicle id="314" depart="1884.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="315" depart="1890.00">
        <route edges="-85 -22 -5 19"/>
    </vehicle>
    <vehicle id="316" depart="1896.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="317" depart="1902.00">
        <route edges="-31 -7 5 22 -22"/>
    </vehicle>
    <vehicle id="318" depart="1908.00">
        <route edges="-39 -19 5 22 85"/>
    </vehicle>
    <vehicle id="319" depart="1914.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="320" depart="1920.00">
        <route edges="-39 -19 5 22 103"/>
    </vehicle>
    <vehicle id="321" depart="1926.00">
        <route edges="-65 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="322" depart="1932.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="323" depart="1938.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="324" depart="1944.00">
        <route edges="-51 -3 5 22 -22"/>
    </vehicle>
    <vehicle id="325" depart="1950.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="326" depart="1956.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="327" depart="1962.00">
        <route edges="-65 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="328" depart="1968.00">
        <route edges="-28 -5 19"/>
    </vehicle>
    <vehicle id="329" depart="1974.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="330" depart="1980.00">
        <route edges="-31 -7 3"/>
    </vehicle>
    <vehicle id="331" depart="1986.00">
        <route edges="-51 -3 5 22 65"/>
    </vehicle>
    <vehicle id="332" depart="1992.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="333" depart="1998.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="334" depart="2004.00">
        <route edges="-85 -22 28"/>
    </vehicle>
    <vehicle id="335" depart="2010.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="336" depart="2016.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="337" depart="2022.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="338" depart="2028.00">
        <route edges="-31 -7 5 22 103"/>
    </vehicle>
    <vehicle id="339" depart="2034.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="340" depart="2040.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="341" depart="2046.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="342" depart="2052.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="343" depart="2058.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="344" depart="2064.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="345" depart="2070.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="346" depart="2076.00">
        <route edges="-31 -7 5 28"/>
    </vehicle>
    <vehicle id="347" depart="2082.00">
        <route edges="-103 -22 -5 3"/>
    </vehicle>
    <vehicle id="348" depart="2088.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="349" depart="2094.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="350" depart="2100.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="351" depart="2106.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="352" depart="2112.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="353" depart="2118.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="354" depart="2124.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="355" depart="2130.00">
        <route edges="-45 -19 3 51"/>
    </vehicle>
    <vehicle id="356" depart="2136.00">
        <route edges="-51 -3 5"/>
    </vehicle>
    <vehicle id="357" depart="2142.00">
        <route edges="-51 -3 5 22 65"/>
    </vehicle>
    <vehicle id="358" depart="2148.00">
        <route edges="3 -3 5 22 65"/>
    </vehicle>
    <vehicle id="359" depart="2154.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="360" depart="2160.00">
        <route edges="-31 -7 5 22 103"/>
    </vehicle>
    <vehicle id="361" depart="2166.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="362" depart="2172.00">
        <route edges="-85 -22 -5 3 -3"/>
    </vehicle>
    <vehicle id="363" depart="2178.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="364" depart="2184.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="365" depart="2190.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="366" depart="2196.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="367" depart="2202.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="368" depart="2208.00">
        <route edges="-51 -3 5 22 85"/>
    </vehicle>
    <vehicle id="369" depart="2214.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="370" depart="2220.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="371" depart="2226.00">
        <route edges="29 -19 5 22 85"/>
    </vehicle>
    <vehicle id="372" depart="2232.00">
        <route edges="-103 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="373" depart="2238.00">
        <route edges="-22 -5 19 -29"/>
    </vehicle>
    <vehicle id="374" depart="2244.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="375" depart="2250.00">
        <route edges="-31 -7 5 22 -22"/>
    </vehicle>
    <vehicle id="376" depart="2256.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="377" depart="2262.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="378" depart="2268.00">
        <route edges="-7 5 22 65"/>
    </vehicle>
    <vehicle id="379" depart="2274.00">
        <route edges="5 -5 7 31"/>
    </vehicle>
    <vehicle id="380" depart="2280.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="381" depart="2286.00">
        <route edges="-7 5 22 103"/>
    </vehicle>
    <vehicle id="382" depart="2292.00">
        <route edges="29 -19 5 28"/>
    </vehicle>
    <vehicle id="383" depart="2298.00">
        <route edges="-31 -7 5 22 -22"/>
    </vehicle>
    <vehicle id="384" depart="2304.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="385" depart="2310.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="386" depart="2316.00">
        <route edges="-85 -22 28"/>
    </vehicle>
    <vehicle id="387" depart="2322.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="388" depart="2328.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="389" depart="2334.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="390" depart="2340.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="391" depart="2346.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="392" depart="2352.00">
        <route edges="-103 -22 -5 19"/>
    </vehicle>
    <vehicle id="393" depart="2358.00">
        <route edges="-51 -3 5 22 65"/>
    </vehicle>
    <vehicle id="394" depart="2364.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="395" depart="2370.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="396" depart="2376.00">
        <route edges="3 -3 7 31"/>
    </vehicle>
    <vehicle id="397" depart="2382.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="398" depart="2388.00">
        <route edges="-51 -3 5 22"/>
    </vehicle>
    <vehicle id="399" depart="2394.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="400" depart="2400.00">
        <route edges="-63 -3 5 22 65"/>
    </vehicle>
    <vehicle id="401" depart="2406.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="402" depart="2412.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="403" depart="2418.00">
        <route edges="-63 -3 5 22 103"/>
    </vehicle>
    <vehicle id="404" depart="2424.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="405" depart="2430.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="406" depart="2436.00">
        <route edges="-51 -3 5 22 85"/>
    </vehicle>
    <vehicle id="407" depart="2442.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="408" depart="2448.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="409" depart="2454.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="410" depart="2460.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="411" depart="2466.00">
        <route edges="-63 -3 5 22"/>
    </vehicle>
    <vehicle id="412" depart="2472.00">
        <route edges="-63 -3 5 22 65"/>
    </vehicle>
    <vehicle id="413" depart="2478.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="414" depart="2484.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="415" depart="2490.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="416" depart="2496.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="417" depart="2502.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="418" depart="2508.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="419" depart="2514.00">
        <route edges="29 -19 5 22 103"/>
    </vehicle>
    <vehicle id="420" depart="2520.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="421" depart="2526.00">
        <route edges="-28 22 85"/>
    </vehicle>
    <vehicle id="422" depart="2532.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="423" depart="2538.00">
        <route edges="29 -19 5 22 65"/>
    </vehicle>
    <vehicle id="424" depart="2544.00">
        <route edges="-7 19 39"/>
    </vehicle>
    <vehicle id="425" depart="2550.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="426" depart="2556.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="427" depart="2562.00">
        <route edges="-85 -22 -5 19"/>
    </vehicle>
    <vehicle id="428" depart="2568.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="429" depart="2574.00">
        <route edges="-7 5 22 103"/>
    </vehicle>
    <vehicle id="430" depart="2580.00">
        <route edges="-103 -22 -5 3"/>
    </vehicle>
    <vehicle id="431" depart="2586.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="432" depart="2592.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="433" depart="2598.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="434" depart="2604.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="435" depart="2610.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="436" depart="2616.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="437" depart="2622.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="438" depart="2628.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="439" depart="2634.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="440" depart="2640.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="441" depart="2646.00">
        <route edges="-39 -19 5 22 103"/>
    </vehicle>
    <vehicle id="442" depart="2652.00">
        <route edges="-39 -19 3"/>
    </vehicle>
    <vehicle id="443" depart="2658.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="444" depart="2664.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="445" depart="2670.00">
        <route edges="19 -19 5 22 85"/>
    </vehicle>
    <vehicle id="446" depart="2676.00">
        <route edges="-103 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="447" depart="2682.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="448" depart="2688.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="449" depart="2694.00">
        <route edges="5 22 85"/>
    </vehicle>
    <vehicle id="450" depart="2700.00">
        <route edges="7 31"/>
    </vehicle>
    <vehicle id="451" depart="2706.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="452" depart="2712.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="453" depart="2718.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="454" depart="2724.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="455" depart="2730.00">
        <route edges="-29 -7 5 22 85"/>
    </vehicle>
    <vehicle id="456" depart="2736.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="457" depart="2742.00">
        <route edges="-28 -5 7 31"/>
    </vehicle>
    <vehicle id="458" depart="2748.00">
        <route edges="-65 -22 -5"/>
    </vehicle>
    <vehicle id="459" depart="2754.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="460" depart="2760.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="461" depart="2766.00">
        <route edges="-65 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="462" depart="2772.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="463" depart="2778.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="464" depart="2784.00">
        <route edges="-22 -5 3 63"/>
    </vehicle>
    <vehicle id="465" depart="2790.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="466" depart="2796.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="467" depart="2802.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="468" depart="2808.00">
        <route edges="-85 -22 -5 7 -7"/>
    </vehicle>
    <vehicle id="469" depart="2814.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="470" depart="2820.00">
        <route edges="-65 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="471" depart="2826.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="472" depart="2832.00">
        <route edges="-63 -3 5 22 65"/>
    </vehicle>
    <vehicle id="473" depart="2838.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="474" depart="2844.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="475" depart="2850.00">
        <route edges="-63 -3 5 22 65"/>
    </vehicle>
    <vehicle id="476" depart="2856.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="477" depart="2862.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="478" depart="2868.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="479" depart="2874.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="480" depart="2880.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="481" depart="2886.00">
        <route edges="-103 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="482" depart="2892.00">
        <route edges="-51 -3 5 22 85"/>
    </vehicle>
    <vehicle id="483" depart="2898.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="484" depart="2904.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="485" depart="2910.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="486" depart="2916.00">
        <route edges="-31 -7 5 28"/>
    </vehicle>
    <vehicle id="487" depart="2922.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="488" depart="2928.00">
        <route edges="-85 -22 -5 7 29"/>
    </vehicle>
    <vehicle id="489" depart="2934.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="490" depart="2940.00">
        <route edges="-65 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="491" depart="2946.00">
        <route edges="-103 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="492" depart="2952.00">
        <route edges="-51 -3 5 22 85"/>
    </vehicle>
    <vehicle id="493" depart="2958.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="494" depart="2964.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="495" depart="2970.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="496" depart="2976.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="497" depart="2982.00">
        <route edges="-65 -22 -5"/>
    </vehicle>
    <vehicle id="498" depart="2988.00">
        <route edges="-63 -3 19 45"/>
    </vehicle>
    <vehicle id="499" depart="2994.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="500" depart="3000.00">
        <route edges="-51 -3 5 22 85"/>
    </vehicle>
    <vehicle id="501" depart="3006.00">
        <route edges="-51 -3 5 22 65"/>
    </vehicle>
    <vehicle id="502" depart="3012.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="503" depart="3018.00">
        <route edges="-45 -29 31"/>
    </vehicle>
    <vehicle id="504" depart="3024.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="505" depart="3030.00">
        <route edges="-45 -19 3 51"/>
    </vehicle>
    <vehicle id="506" depart="3036.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="507" depart="3042.00">
        <route edges="-19 3 63"/>
    </vehicle>
    <vehicle id="508" depart="3048.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="509" depart="3054.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="510" depart="3060.00">
        <route edges="-51 -3 19 39"/>
    </vehicle>
    <vehicle id="511" depart="3066.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="512" depart="3072.00">
        <route edges="-51 -3 5 28"/>
    </vehicle>
    <vehicle id="513" depart="3078.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="514" depart="3084.00">
        <route edges="-51 -3 5 22 85"/>
    </vehicle>
    <vehicle id="515" depart="3090.00">
        <route edges="-65 -22 -5 7 -7"/>
    </vehicle>
    <vehicle id="516" depart="3096.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="517" depart="3102.00">
        <route edges="-103 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="518" depart="3108.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="519" depart="3114.00">
        <route edges="-31 -7 5 22 103"/>
    </vehicle>
    <vehicle id="520" depart="3120.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="521" depart="3126.00">
        <route edges="19 -19 5 22 85"/>
    </vehicle>
    <vehicle id="522" depart="3132.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="523" depart="3138.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="524" depart="3144.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="525" depart="3150.00">
        <route edges="-31 -7 5 22 -22"/>
    </vehicle>
    <vehicle id="526" depart="3156.00">
        <route edges="-51 -3 5 28"/>
    </vehicle>
    <vehicle id="527" depart="3162.00">
        <route edges="-31 -7 5 28"/>
    </vehicle>
    <vehicle id="528" depart="3168.00">
        <route edges="-28 -5 19 39"/>
    </vehicle>
    <vehicle id="529" depart="3174.00">
        <route edges="-31 -7 5 28"/>
    </vehicle>
    <vehicle id="530" depart="3180.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="531" depart="3186.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="532" depart="3192.00">
        <route edges="-63 -3 5 22 85"/>
    </vehicle>
    <vehicle id="533" depart="3198.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="534" depart="3204.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="535" depart="3210.00">
        <route edges="-3 19 39"/>
    </vehicle>
    <vehicle id="536" depart="3216.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="537" depart="3222.00">
        <route edges="29 39"/>
    </vehicle>
    <vehicle id="538" depart="3228.00">
        <route edges="-3 5 22 85"/>
    </vehicle>
    <vehicle id="539" depart="3234.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="540" depart="3240.00">
        <route edges="-85 -22 -5 3 -3"/>
    </vehicle>
    <vehicle id="541" depart="3246.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="542" depart="3252.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="543" depart="3258.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="544" depart="3264.00">
        <route edges="-39 -19 3 51"/>
    </vehicle>
    <vehicle id="545" depart="3270.00">
        <route edges="29 -19 5 22 85"/>
    </vehicle>
    <vehicle id="546" depart="3276.00">
        <route edges="3 -3 5 22 85"/>
    </vehicle>
    <vehicle id="547" depart="3282.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="548" depart="3288.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="549" depart="3294.00">
        <route edges="-85 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="550" depart="3300.00">
        <route edges="-7 5 22 85"/>
    </vehicle>
    <vehicle id="551" depart="3306.00">
        <route edges="-85 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="552" depart="3312.00">
        <route edges="-39 -19 3"/>
    </vehicle>
    <vehicle id="553" depart="3318.00">
        <route edges="-103 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="554" depart="3324.00">
        <route edges="-31 29 45"/>
    </vehicle>
    <vehicle id="555" depart="3330.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
    <vehicle id="556" depart="3336.00">
        <route edges="-3 5 22 65"/>
    </vehicle>
    <vehicle id="557" depart="3342.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="558" depart="3348.00">
        <route edges="-31 29 39"/>
    </vehicle>
    <vehicle id="559" depart="3354.00">
        <route edges="-31 -7 5 22 65"/>
    </vehicle>
    <vehicle id="560" depart="3360.00">
        <route edges="-65 -22 -5 3 51"/>
    </vehicle>
    <vehicle id="561" depart="3366.00">
        <route edges="-103 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="562" depart="3372.00">
        <route edges="-39 -19 5 22 85"/>
    </vehicle>
    <vehicle id="563" depart="3378.00">
        <route edges="-39 -29 31"/>
    </vehicle>
    <vehicle id="564" depart="3384.00">
        <route edges="19 -19 5 22 85"/>
    </vehicle>
    <vehicle id="565" depart="3390.00">
        <route edges="-39 -19 5 22 103"/>
    </vehicle>
    <vehicle id="566" depart="3396.00">
        <route edges="-39 -19 3 63"/>
    </vehicle>
    <vehicle id="567" depart="3402.00">
        <route edges="-39 -19 5 28"/>
    </vehicle>
    <vehicle id="568" depart="3408.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="569" depart="3414.00">
        <route edges="-28 22 65"/>
    </vehicle>
    <vehicle id="570" depart="3420.00">
        <route edges="3 -3 5 22 85"/>
    </vehicle>
    <vehicle id="571" depart="3426.00">
        <route edges="-39 -19 5 22 85"/>
    </vehicle>
    <vehicle id="572" depart="3432.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="573" depart="3438.00">
        <route edges="29 -19 5 22 103"/>
    </vehicle>
    <vehicle id="574" depart="3444.00">
        <route edges="-28 -5 3 51"/>
    </vehicle>
    <vehicle id="575" depart="3450.00">
        <route edges="-85 -22 -5 3 63"/>
    </vehicle>
    <vehicle id="576" depart="3456.00">
        <route edges="-39 -19 5 22 103"/>
    </vehicle>
    <vehicle id="577" depart="3462.00">
        <route edges="-31 -7 5 22 85"/>
    </vehicle>
    <vehicle id="578" depart="3468.00">
        <route edges="-39 -29"/>
    </vehicle>
    <vehicle id="579" depart="3474.00">
        <route edges="-31 -7 5 22 103"/>
    </vehicle>
    <vehicle id="580" depart="3480.00">
        <route edges="-51 -3 19 45"/>
    </vehicle>
    <vehicle id="581" depart="3486.00">
        <route edges="-31 -7 3 63"/>
    </vehicle>
    <vehicle id="582" depart="3492.00">
        <route edges="22 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="583" depart="3498.00">
        <route edges="-28 -5 7 29"/>
    </vehicle>
    <vehicle id="584" depart="3504.00">
        <route edges="-51 -3 5 28"/>
    </vehicle>
    <vehicle id="585" depart="3510.00">
        <route edges="-7 5 22 85"/>
    </vehicle>
    <vehicle id="586" depart="3516.00">
        <route edges="-85 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="587" depart="3522.00">
        <route edges="-28 22 85"/>
    </vehicle>
    <vehicle id="588" depart="3528.00">
        <route edges="-65 -22 -5 7 31"/>
    </vehicle>
    <vehicle id="589" depart="3534.00">
        <route edges="-29 -7 3 63"/>
    </vehicle>
    <vehicle id="590" depart="3540.00">
        <route edges="-45 -19 3 51"/>
    </vehicle>
    <vehicle id="591" depart="3546.00">
        <route edges="-63 -3 7 31"/>
    </vehicle>
    <vehicle id="592" depart="3552.00">
        <route edges="29 -19 5 22 65"/>
    </vehicle>
    <vehicle id="593" depart="3558.00">
        <route edges="-31 -7 5 22 103"/>
    </vehicle>
    <vehicle id="594" depart="3564.00">
        <route edges="-65 -22 28"/>
    </vehicle>
    <vehicle id="595" depart="3570.00">
        <route edges="-51 -3 5 22 103"/>
    </vehicle>
    <vehicle id="596" depart="3576.00">
        <route edges="-5 7 31"/>
    </vehicle>
    <vehicle id="597" depart="3582.00">
        <route edges="-103 -22 -5 19 39"/>
    </vehicle>
    <vehicle id="598" depart="3588.00">
        <route edges="-31 29 45"/>
    </vehicle>
    <vehicle id="599" depart="3594.00">
        <route edges="-63 -3 19 39"/>
    </vehicle>
</routes>
