<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T21:40:14.350520+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/tmp/tmp3ub06e2d/moved.nod.xml"/>
        <edge-files value="/tmp/tmp3ub06e2d/moved.edg.xml"/>
        <connection-files value="/tmp/tmp3ub06e2d/plain.con.xml"/>
    </input>

    <output>
        <output-file value="/work/main/districts/sample/network.net.xml"/>
    </output>

    <tls_building>
        <tls.layout value="opposites"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,3550.00,1520.00" origBoundary="0.00,0.00,3550.00,1520.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="7.33" length="11.73" shape="392.00,413.60 391.65,409.75 390.60,407.00 388.85,405.35 386.40,404.80"/>
    </edge>
    <edge id=":A0_1" function="internal">
        <lane id=":A0_1_0" index="0" speed="13.89" length="27.43" shape="392.00,413.60 392.50,404.98 393.60,398.61 394.70,392.94 395.20,386.40"/>
        <lane id=":A0_1_1" index="1" speed="13.89" length="27.43" shape="395.20,413.60 395.70,404.98 396.80,398.61 397.90,392.94 398.40,386.40"/>
    </edge>
    <edge id=":A0_3" function="internal">
        <lane id=":A0_3_0" index="0" speed="10.36" length="7.16" shape="398.40,413.60 399.35,406.95 399.58,406.57"/>
    </edge>
    <edge id=":A0_16" function="internal">
        <lane id=":A0_16_0" index="0" speed="10.36" length="17.36" shape="399.58,406.57 402.20,402.20 406.95,399.35 413.60,398.40"/>
    </edge>
    <edge id=":A0_4" function="internal">
        <lane id=":A0_4_0" index="0" speed="7.33" length="11.73" shape="413.60,408.00 409.75,408.35 407.00,409.40 405.35,411.15 404.80,413.60"/>
    </edge>
    <edge id=":A0_5" function="internal">
        <lane id=":A0_5_0" index="0" speed="13.89" length="27.43" shape="413.60,408.00 404.98,407.50 398.61,406.40 392.94,405.30 386.40,404.80"/>
        <lane id=":A0_5_1" index="1" speed="13.89" length="27.43" shape="413.60,404.80 404.98,404.30 398.61,403.20 392.94,402.10 386.40,401.60"/>
    </edge>
    <edge id=":A0_7" function="internal">
        <lane id=":A0_7_0" index="0" speed="10.36" length="7.16" shape="413.60,401.60 406.95,400.65 406.57,400.42"/>
    </edge>
    <edge id=":A0_17" function="internal">
        <lane id=":A0_17_0" index="0" speed="10.36" length="17.36" shape="406.57,400.42 402.20,397.80 399.35,393.05 398.40,386.40"/>
    </edge>
    <edge id=":A0_8" function="internal">
        <lane id=":A0_8_0" index="0" speed="7.33" length="11.73" shape="408.00,386.40 408.35,390.25 409.40,393.00 411.15,394.65 413.60,395.20"/>
    </edge>
    <edge id=":A0_9" function="internal">
        <lane id=":A0_9_0" index="0" speed="13.89" length="27.43" shape="408.00,386.40 407.50,395.02 406.40,401.39 405.30,407.06 404.80,413.60"/>
        <lane id=":A0_9_1" index="1" speed="13.89" length="27.43" shape="404.80,386.40 404.30,395.02 403.20,401.39 402.10,407.06 401.60,413.60"/>
    </edge>
    <edge id=":A0_11" function="internal">
        <lane id=":A0_11_0" index="0" speed="10.36" length="7.16" shape="401.60,386.40 400.65,393.05 400.42,393.43"/>
    </edge>
    <edge id=":A0_18" function="internal">
        <lane id=":A0_18_0" index="0" speed="10.36" length="17.36" shape="400.42,393.43 397.80,397.80 393.05,400.65 386.40,401.60"/>
    </edge>
    <edge id=":A0_12" function="internal">
        <lane id=":A0_12_0" index="0" speed="7.33" length="11.73" shape="386.40,392.00 390.25,391.65 393.00,390.60 394.65,388.85 395.20,386.40"/>
    </edge>
    <edge id=":A0_13" function="internal">
        <lane id=":A0_13_0" index="0" speed="13.89" length="27.43" shape="386.40,392.00 395.02,392.50 401.39,393.60 407.06,394.70 413.60,395.20"/>
        <lane id=":A0_13_1" index="1" speed="13.89" length="27.43" shape="386.40,395.20 395.02,395.70 401.39,396.80 407.06,397.90 413.60,398.40"/>
    </edge>
    <edge id=":A0_15" function="internal">
        <lane id=":A0_15_0" index="0" speed="10.36" length="7.16" shape="386.40,398.40 393.05,399.35 393.43,399.58"/>
    </edge>
    <edge id=":A0_19" function="internal">
        <lane id=":A0_19_0" index="0" speed="10.36" length="17.36" shape="393.43,399.58 397.80,402.20 400.65,406.95 401.60,413.60"/>
    </edge>
    <edge id=":A0A1.620.00_0" function="internal">
        <lane id=":A0A1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="404.80,1036.00 405.30,1038.46 406.40,1040.00 407.50,1041.54 408.00,1044.00"/>
        <lane id=":A0A1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="401.60,1036.00 402.10,1038.46 403.20,1040.00 404.30,1041.54 404.80,1044.00"/>
        <lane id=":A0A1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="401.60,1036.00 401.60,1044.00"/>
    </edge>
    <edge id=":A0B0.620.00_0" function="internal">
        <lane id=":A0B0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="966.00,395.20 968.46,394.70 970.00,393.60 971.54,392.50 974.00,392.00"/>
        <lane id=":A0B0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="966.00,398.40 968.46,397.90 970.00,396.80 971.54,395.70 974.00,395.20"/>
        <lane id=":A0B0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="966.00,398.40 974.00,398.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="7.33" length="11.73" shape="392.00,1133.60 391.65,1129.75 390.60,1127.00 388.85,1125.35 386.40,1124.80"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" speed="13.89" length="27.43" shape="392.00,1133.60 392.50,1124.98 393.60,1118.61 394.70,1112.94 395.20,1106.40"/>
        <lane id=":A1_1_1" index="1" speed="13.89" length="27.43" shape="395.20,1133.60 395.70,1124.98 396.80,1118.61 397.90,1112.94 398.40,1106.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="10.36" length="7.16" shape="398.40,1133.60 399.35,1126.95 399.58,1126.57"/>
    </edge>
    <edge id=":A1_16" function="internal">
        <lane id=":A1_16_0" index="0" speed="10.36" length="17.36" shape="399.58,1126.57 402.20,1122.20 406.95,1119.35 413.60,1118.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="7.33" length="11.73" shape="413.60,1128.00 409.75,1128.35 407.00,1129.40 405.35,1131.15 404.80,1133.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="13.89" length="27.43" shape="413.60,1128.00 404.98,1127.50 398.61,1126.40 392.94,1125.30 386.40,1124.80"/>
        <lane id=":A1_5_1" index="1" speed="13.89" length="27.43" shape="413.60,1124.80 404.98,1124.30 398.61,1123.20 392.94,1122.10 386.40,1121.60"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" speed="10.36" length="7.16" shape="413.60,1121.60 406.95,1120.65 406.57,1120.42"/>
    </edge>
    <edge id=":A1_17" function="internal">
        <lane id=":A1_17_0" index="0" speed="10.36" length="17.36" shape="406.57,1120.42 402.20,1117.80 399.35,1113.05 398.40,1106.40"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="7.33" length="11.73" shape="408.00,1106.40 408.35,1110.25 409.40,1113.00 411.15,1114.65 413.60,1115.20"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" speed="13.89" length="27.43" shape="408.00,1106.40 407.50,1115.02 406.40,1121.39 405.30,1127.06 404.80,1133.60"/>
        <lane id=":A1_9_1" index="1" speed="13.89" length="27.43" shape="404.80,1106.40 404.30,1115.02 403.20,1121.39 402.10,1127.06 401.60,1133.60"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" speed="10.36" length="7.16" shape="401.60,1106.40 400.65,1113.05 400.42,1113.43"/>
    </edge>
    <edge id=":A1_18" function="internal">
        <lane id=":A1_18_0" index="0" speed="10.36" length="17.36" shape="400.42,1113.43 397.80,1117.80 393.05,1120.65 386.40,1121.60"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" speed="7.33" length="11.73" shape="386.40,1112.00 390.25,1111.65 393.00,1110.60 394.65,1108.85 395.20,1106.40"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" speed="13.89" length="27.43" shape="386.40,1112.00 395.02,1112.50 401.39,1113.60 407.06,1114.70 413.60,1115.20"/>
        <lane id=":A1_13_1" index="1" speed="13.89" length="27.43" shape="386.40,1115.20 395.02,1115.70 401.39,1116.80 407.06,1117.90 413.60,1118.40"/>
    </edge>
    <edge id=":A1_15" function="internal">
        <lane id=":A1_15_0" index="0" speed="10.36" length="7.16" shape="386.40,1118.40 393.05,1119.35 393.43,1119.58"/>
    </edge>
    <edge id=":A1_19" function="internal">
        <lane id=":A1_19_0" index="0" speed="10.36" length="17.36" shape="393.43,1119.58 397.80,1122.20 400.65,1126.95 401.60,1133.60"/>
    </edge>
    <edge id=":A1A0.620.00_0" function="internal">
        <lane id=":A1A0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="395.20,484.00 394.70,481.54 393.60,480.00 392.50,478.46 392.00,476.00"/>
        <lane id=":A1A0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="398.40,484.00 397.90,481.54 396.80,480.00 395.70,478.46 395.20,476.00"/>
        <lane id=":A1A0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="398.40,484.00 398.40,476.00"/>
    </edge>
    <edge id=":A1B1.620.00_0" function="internal">
        <lane id=":A1B1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="966.00,1115.20 968.46,1114.70 970.00,1113.60 971.54,1112.50 974.00,1112.00"/>
        <lane id=":A1B1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="966.00,1118.40 968.46,1117.90 970.00,1116.80 971.54,1115.70 974.00,1115.20"/>
        <lane id=":A1B1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="966.00,1118.40 974.00,1118.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="7.33" length="11.73" shape="1042.00,413.60 1041.65,409.75 1040.60,407.00 1038.85,405.35 1036.40,404.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="13.89" length="27.43" shape="1042.00,413.60 1042.50,404.98 1043.60,398.61 1044.70,392.94 1045.20,386.40"/>
        <lane id=":B0_1_1" index="1" speed="13.89" length="27.43" shape="1045.20,413.60 1045.70,404.98 1046.80,398.61 1047.90,392.94 1048.40,386.40"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="10.36" length="7.16" shape="1048.40,413.60 1049.35,406.95 1049.58,406.57"/>
    </edge>
    <edge id=":B0_16" function="internal">
        <lane id=":B0_16_0" index="0" speed="10.36" length="17.36" shape="1049.58,406.57 1052.20,402.20 1056.95,399.35 1063.60,398.40"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" speed="7.33" length="11.73" shape="1063.60,408.00 1059.75,408.35 1057.00,409.40 1055.35,411.15 1054.80,413.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="27.43" shape="1063.60,408.00 1054.98,407.50 1048.61,406.40 1042.94,405.30 1036.40,404.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="27.43" shape="1063.60,404.80 1054.98,404.30 1048.61,403.20 1042.94,402.10 1036.40,401.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="10.36" length="7.16" shape="1063.60,401.60 1056.95,400.65 1056.57,400.42"/>
    </edge>
    <edge id=":B0_17" function="internal">
        <lane id=":B0_17_0" index="0" speed="10.36" length="17.36" shape="1056.57,400.42 1052.20,397.80 1049.35,393.05 1048.40,386.40"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="7.33" length="11.73" shape="1058.00,386.40 1058.35,390.25 1059.40,393.00 1061.15,394.65 1063.60,395.20"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" speed="13.89" length="27.43" shape="1058.00,386.40 1057.50,395.02 1056.40,401.39 1055.30,407.06 1054.80,413.60"/>
        <lane id=":B0_9_1" index="1" speed="13.89" length="27.43" shape="1054.80,386.40 1054.30,395.02 1053.20,401.39 1052.10,407.06 1051.60,413.60"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" speed="10.36" length="7.16" shape="1051.60,386.40 1050.65,393.05 1050.42,393.43"/>
    </edge>
    <edge id=":B0_18" function="internal">
        <lane id=":B0_18_0" index="0" speed="10.36" length="17.36" shape="1050.42,393.43 1047.80,397.80 1043.05,400.65 1036.40,401.60"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" speed="7.33" length="11.73" shape="1036.40,392.00 1040.25,391.65 1043.00,390.60 1044.65,388.85 1045.20,386.40"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" speed="13.89" length="27.43" shape="1036.40,392.00 1045.02,392.50 1051.39,393.60 1057.06,394.70 1063.60,395.20"/>
        <lane id=":B0_13_1" index="1" speed="13.89" length="27.43" shape="1036.40,395.20 1045.02,395.70 1051.39,396.80 1057.06,397.90 1063.60,398.40"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" speed="10.36" length="7.16" shape="1036.40,398.40 1043.05,399.35 1043.43,399.58"/>
    </edge>
    <edge id=":B0_19" function="internal">
        <lane id=":B0_19_0" index="0" speed="10.36" length="17.36" shape="1043.43,399.58 1047.80,402.20 1050.65,406.95 1051.60,413.60"/>
    </edge>
    <edge id=":B0A0.620.00_0" function="internal">
        <lane id=":B0A0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="484.00,404.80 481.54,405.30 480.00,406.40 478.46,407.50 476.00,408.00"/>
        <lane id=":B0A0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="484.00,401.60 481.54,402.10 480.00,403.20 478.46,404.30 476.00,404.80"/>
        <lane id=":B0A0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="484.00,401.60 476.00,401.60"/>
    </edge>
    <edge id=":B0B1.620.00_0" function="internal">
        <lane id=":B0B1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1054.80,1036.00 1055.30,1038.46 1056.40,1040.00 1057.50,1041.54 1058.00,1044.00"/>
        <lane id=":B0B1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1051.60,1036.00 1052.10,1038.46 1053.20,1040.00 1054.30,1041.54 1054.80,1044.00"/>
        <lane id=":B0B1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1051.60,1036.00 1051.60,1044.00"/>
    </edge>
    <edge id=":B0C0.620.00_0" function="internal">
        <lane id=":B0C0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1746.00,395.20 1748.46,394.70 1750.00,393.60 1751.54,392.50 1754.00,392.00"/>
        <lane id=":B0C0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1746.00,398.40 1748.46,397.90 1750.00,396.80 1751.54,395.70 1754.00,395.20"/>
        <lane id=":B0C0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1746.00,398.40 1754.00,398.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="7.33" length="11.73" shape="1042.00,1133.60 1041.65,1129.75 1040.60,1127.00 1038.85,1125.35 1036.40,1124.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="27.43" shape="1042.00,1133.60 1042.50,1124.98 1043.60,1118.61 1044.70,1112.94 1045.20,1106.40"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="27.43" shape="1045.20,1133.60 1045.70,1124.98 1046.80,1118.61 1047.90,1112.94 1048.40,1106.40"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="10.36" length="7.16" shape="1048.40,1133.60 1049.35,1126.95 1049.58,1126.57"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="10.36" length="17.36" shape="1049.58,1126.57 1052.20,1122.20 1056.95,1119.35 1063.60,1118.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="7.33" length="11.73" shape="1063.60,1128.00 1059.75,1128.35 1057.00,1129.40 1055.35,1131.15 1054.80,1133.60"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="27.43" shape="1063.60,1128.00 1054.98,1127.50 1048.61,1126.40 1042.94,1125.30 1036.40,1124.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="27.43" shape="1063.60,1124.80 1054.98,1124.30 1048.61,1123.20 1042.94,1122.10 1036.40,1121.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="10.36" length="7.16" shape="1063.60,1121.60 1056.95,1120.65 1056.57,1120.42"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="10.36" length="17.36" shape="1056.57,1120.42 1052.20,1117.80 1049.35,1113.05 1048.40,1106.40"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="7.33" length="11.73" shape="1058.00,1106.40 1058.35,1110.25 1059.40,1113.00 1061.15,1114.65 1063.60,1115.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="27.43" shape="1058.00,1106.40 1057.50,1115.02 1056.40,1121.39 1055.30,1127.06 1054.80,1133.60"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="27.43" shape="1054.80,1106.40 1054.30,1115.02 1053.20,1121.39 1052.10,1127.06 1051.60,1133.60"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="10.36" length="7.16" shape="1051.60,1106.40 1050.65,1113.05 1050.42,1113.43"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" speed="10.36" length="17.36" shape="1050.42,1113.43 1047.80,1117.80 1043.05,1120.65 1036.40,1121.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="7.33" length="11.73" shape="1036.40,1112.00 1040.25,1111.65 1043.00,1110.60 1044.65,1108.85 1045.20,1106.40"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="27.43" shape="1036.40,1112.00 1045.02,1112.50 1051.39,1113.60 1057.06,1114.70 1063.60,1115.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="27.43" shape="1036.40,1115.20 1045.02,1115.70 1051.39,1116.80 1057.06,1117.90 1063.60,1118.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="10.36" length="7.16" shape="1036.40,1118.40 1043.05,1119.35 1043.43,1119.58"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" speed="10.36" length="17.36" shape="1043.43,1119.58 1047.80,1122.20 1050.65,1126.95 1051.60,1133.60"/>
    </edge>
    <edge id=":B1A1.620.00_0" function="internal">
        <lane id=":B1A1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="484.00,1124.80 481.54,1125.30 480.00,1126.40 478.46,1127.50 476.00,1128.00"/>
        <lane id=":B1A1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="484.00,1121.60 481.54,1122.10 480.00,1123.20 478.46,1124.30 476.00,1124.80"/>
        <lane id=":B1A1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="484.00,1121.60 476.00,1121.60"/>
    </edge>
    <edge id=":B1B0.620.00_0" function="internal">
        <lane id=":B1B0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1045.20,484.00 1044.70,481.54 1043.60,480.00 1042.50,478.46 1042.00,476.00"/>
        <lane id=":B1B0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1048.40,484.00 1047.90,481.54 1046.80,480.00 1045.70,478.46 1045.20,476.00"/>
        <lane id=":B1B0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1048.40,484.00 1048.40,476.00"/>
    </edge>
    <edge id=":B1C1.620.00_0" function="internal">
        <lane id=":B1C1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1746.00,1115.20 1748.46,1114.70 1750.00,1113.60 1751.54,1112.50 1754.00,1112.00"/>
        <lane id=":B1C1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1746.00,1118.40 1748.46,1117.90 1750.00,1116.80 1751.54,1115.70 1754.00,1115.20"/>
        <lane id=":B1C1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1746.00,1118.40 1754.00,1118.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="7.33" length="11.73" shape="1822.00,413.60 1821.65,409.75 1820.60,407.00 1818.85,405.35 1816.40,404.80"/>
    </edge>
    <edge id=":C0_1" function="internal">
        <lane id=":C0_1_0" index="0" speed="13.89" length="27.43" shape="1822.00,413.60 1822.50,404.98 1823.60,398.61 1824.70,392.94 1825.20,386.40"/>
        <lane id=":C0_1_1" index="1" speed="13.89" length="27.43" shape="1825.20,413.60 1825.70,404.98 1826.80,398.61 1827.90,392.94 1828.40,386.40"/>
    </edge>
    <edge id=":C0_3" function="internal">
        <lane id=":C0_3_0" index="0" speed="10.36" length="7.16" shape="1828.40,413.60 1829.35,406.95 1829.58,406.57"/>
    </edge>
    <edge id=":C0_16" function="internal">
        <lane id=":C0_16_0" index="0" speed="10.36" length="17.36" shape="1829.58,406.57 1832.20,402.20 1836.95,399.35 1843.60,398.40"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" speed="7.33" length="11.73" shape="1843.60,408.00 1839.75,408.35 1837.00,409.40 1835.35,411.15 1834.80,413.60"/>
    </edge>
    <edge id=":C0_5" function="internal">
        <lane id=":C0_5_0" index="0" speed="13.89" length="27.43" shape="1843.60,408.00 1834.98,407.50 1828.61,406.40 1822.94,405.30 1816.40,404.80"/>
        <lane id=":C0_5_1" index="1" speed="13.89" length="27.43" shape="1843.60,404.80 1834.98,404.30 1828.61,403.20 1822.94,402.10 1816.40,401.60"/>
    </edge>
    <edge id=":C0_7" function="internal">
        <lane id=":C0_7_0" index="0" speed="10.36" length="7.16" shape="1843.60,401.60 1836.95,400.65 1836.57,400.42"/>
    </edge>
    <edge id=":C0_17" function="internal">
        <lane id=":C0_17_0" index="0" speed="10.36" length="17.36" shape="1836.57,400.42 1832.20,397.80 1829.35,393.05 1828.40,386.40"/>
    </edge>
    <edge id=":C0_8" function="internal">
        <lane id=":C0_8_0" index="0" speed="7.33" length="11.73" shape="1838.00,386.40 1838.35,390.25 1839.40,393.00 1841.15,394.65 1843.60,395.20"/>
    </edge>
    <edge id=":C0_9" function="internal">
        <lane id=":C0_9_0" index="0" speed="13.89" length="27.43" shape="1838.00,386.40 1837.50,395.02 1836.40,401.39 1835.30,407.06 1834.80,413.60"/>
        <lane id=":C0_9_1" index="1" speed="13.89" length="27.43" shape="1834.80,386.40 1834.30,395.02 1833.20,401.39 1832.10,407.06 1831.60,413.60"/>
    </edge>
    <edge id=":C0_11" function="internal">
        <lane id=":C0_11_0" index="0" speed="10.36" length="7.16" shape="1831.60,386.40 1830.65,393.05 1830.42,393.43"/>
    </edge>
    <edge id=":C0_18" function="internal">
        <lane id=":C0_18_0" index="0" speed="10.36" length="17.36" shape="1830.42,393.43 1827.80,397.80 1823.05,400.65 1816.40,401.60"/>
    </edge>
    <edge id=":C0_12" function="internal">
        <lane id=":C0_12_0" index="0" speed="7.33" length="11.73" shape="1816.40,392.00 1820.25,391.65 1823.00,390.60 1824.65,388.85 1825.20,386.40"/>
    </edge>
    <edge id=":C0_13" function="internal">
        <lane id=":C0_13_0" index="0" speed="13.89" length="27.43" shape="1816.40,392.00 1825.02,392.50 1831.39,393.60 1837.06,394.70 1843.60,395.20"/>
        <lane id=":C0_13_1" index="1" speed="13.89" length="27.43" shape="1816.40,395.20 1825.02,395.70 1831.39,396.80 1837.06,397.90 1843.60,398.40"/>
    </edge>
    <edge id=":C0_15" function="internal">
        <lane id=":C0_15_0" index="0" speed="10.36" length="7.16" shape="1816.40,398.40 1823.05,399.35 1823.43,399.58"/>
    </edge>
    <edge id=":C0_19" function="internal">
        <lane id=":C0_19_0" index="0" speed="10.36" length="17.36" shape="1823.43,399.58 1827.80,402.20 1830.65,406.95 1831.60,413.60"/>
    </edge>
    <edge id=":C0B0.620.00_0" function="internal">
        <lane id=":C0B0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1134.00,404.80 1131.54,405.30 1130.00,406.40 1128.46,407.50 1126.00,408.00"/>
        <lane id=":C0B0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1134.00,401.60 1131.54,402.10 1130.00,403.20 1128.46,404.30 1126.00,404.80"/>
        <lane id=":C0B0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1134.00,401.60 1126.00,401.60"/>
    </edge>
    <edge id=":C0C1.620.00_0" function="internal">
        <lane id=":C0C1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1834.80,1036.00 1835.30,1038.46 1836.40,1040.00 1837.50,1041.54 1838.00,1044.00"/>
        <lane id=":C0C1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1831.60,1036.00 1832.10,1038.46 1833.20,1040.00 1834.30,1041.54 1834.80,1044.00"/>
        <lane id=":C0C1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1831.60,1036.00 1831.60,1044.00"/>
    </edge>
    <edge id=":C0D0.620.00_0" function="internal">
        <lane id=":C0D0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="2446.00,395.20 2448.46,394.70 2450.00,393.60 2451.54,392.50 2454.00,392.00"/>
        <lane id=":C0D0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="2446.00,398.40 2448.46,397.90 2450.00,396.80 2451.54,395.70 2454.00,395.20"/>
        <lane id=":C0D0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="2446.00,398.40 2454.00,398.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="7.33" length="11.73" shape="1822.00,1133.60 1821.65,1129.75 1820.60,1127.00 1818.85,1125.35 1816.40,1124.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="27.43" shape="1822.00,1133.60 1822.50,1124.98 1823.60,1118.61 1824.70,1112.94 1825.20,1106.40"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="27.43" shape="1825.20,1133.60 1825.70,1124.98 1826.80,1118.61 1827.90,1112.94 1828.40,1106.40"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="10.36" length="7.16" shape="1828.40,1133.60 1829.35,1126.95 1829.58,1126.57"/>
    </edge>
    <edge id=":C1_16" function="internal">
        <lane id=":C1_16_0" index="0" speed="10.36" length="17.36" shape="1829.58,1126.57 1832.20,1122.20 1836.95,1119.35 1843.60,1118.40"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" speed="7.33" length="11.73" shape="1843.60,1128.00 1839.75,1128.35 1837.00,1129.40 1835.35,1131.15 1834.80,1133.60"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="13.89" length="27.43" shape="1843.60,1128.00 1834.98,1127.50 1828.61,1126.40 1822.94,1125.30 1816.40,1124.80"/>
        <lane id=":C1_5_1" index="1" speed="13.89" length="27.43" shape="1843.60,1124.80 1834.98,1124.30 1828.61,1123.20 1822.94,1122.10 1816.40,1121.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="10.36" length="7.16" shape="1843.60,1121.60 1836.95,1120.65 1836.57,1120.42"/>
    </edge>
    <edge id=":C1_17" function="internal">
        <lane id=":C1_17_0" index="0" speed="10.36" length="17.36" shape="1836.57,1120.42 1832.20,1117.80 1829.35,1113.05 1828.40,1106.40"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="7.33" length="11.73" shape="1838.00,1106.40 1838.35,1110.25 1839.40,1113.00 1841.15,1114.65 1843.60,1115.20"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" speed="13.89" length="27.43" shape="1838.00,1106.40 1837.50,1115.02 1836.40,1121.39 1835.30,1127.06 1834.80,1133.60"/>
        <lane id=":C1_9_1" index="1" speed="13.89" length="27.43" shape="1834.80,1106.40 1834.30,1115.02 1833.20,1121.39 1832.10,1127.06 1831.60,1133.60"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" speed="10.36" length="7.16" shape="1831.60,1106.40 1830.65,1113.05 1830.42,1113.43"/>
    </edge>
    <edge id=":C1_18" function="internal">
        <lane id=":C1_18_0" index="0" speed="10.36" length="17.36" shape="1830.42,1113.43 1827.80,1117.80 1823.05,1120.65 1816.40,1121.60"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" speed="7.33" length="11.73" shape="1816.40,1112.00 1820.25,1111.65 1823.00,1110.60 1824.65,1108.85 1825.20,1106.40"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" speed="13.89" length="27.43" shape="1816.40,1112.00 1825.02,1112.50 1831.39,1113.60 1837.06,1114.70 1843.60,1115.20"/>
        <lane id=":C1_13_1" index="1" speed="13.89" length="27.43" shape="1816.40,1115.20 1825.02,1115.70 1831.39,1116.80 1837.06,1117.90 1843.60,1118.40"/>
    </edge>
    <edge id=":C1_15" function="internal">
        <lane id=":C1_15_0" index="0" speed="10.36" length="7.16" shape="1816.40,1118.40 1823.05,1119.35 1823.43,1119.58"/>
    </edge>
    <edge id=":C1_19" function="internal">
        <lane id=":C1_19_0" index="0" speed="10.36" length="17.36" shape="1823.43,1119.58 1827.80,1122.20 1830.65,1126.95 1831.60,1133.60"/>
    </edge>
    <edge id=":C1B1.620.00_0" function="internal">
        <lane id=":C1B1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1134.00,1124.80 1131.54,1125.30 1130.00,1126.40 1128.46,1127.50 1126.00,1128.00"/>
        <lane id=":C1B1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1134.00,1121.60 1131.54,1122.10 1130.00,1123.20 1128.46,1124.30 1126.00,1124.80"/>
        <lane id=":C1B1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1134.00,1121.60 1126.00,1121.60"/>
    </edge>
    <edge id=":C1C0.620.00_0" function="internal">
        <lane id=":C1C0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1825.20,484.00 1824.70,481.54 1823.60,480.00 1822.50,478.46 1822.00,476.00"/>
        <lane id=":C1C0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1828.40,484.00 1827.90,481.54 1826.80,480.00 1825.70,478.46 1825.20,476.00"/>
        <lane id=":C1C0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1828.40,484.00 1828.40,476.00"/>
    </edge>
    <edge id=":C1D1.620.00_0" function="internal">
        <lane id=":C1D1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="2446.00,1115.20 2448.46,1114.70 2450.00,1113.60 2451.54,1112.50 2454.00,1112.00"/>
        <lane id=":C1D1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="2446.00,1118.40 2448.46,1117.90 2450.00,1116.80 2451.54,1115.70 2454.00,1115.20"/>
        <lane id=":C1D1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="2446.00,1118.40 2454.00,1118.40"/>
    </edge>
    <edge id=":D0_0" function="internal">
        <lane id=":D0_0_0" index="0" speed="7.33" length="11.73" shape="2522.00,413.60 2521.65,409.75 2520.60,407.00 2518.85,405.35 2516.40,404.80"/>
    </edge>
    <edge id=":D0_1" function="internal">
        <lane id=":D0_1_0" index="0" speed="13.89" length="27.43" shape="2522.00,413.60 2522.50,404.98 2523.60,398.61 2524.70,392.94 2525.20,386.40"/>
        <lane id=":D0_1_1" index="1" speed="13.89" length="27.43" shape="2525.20,413.60 2525.70,404.98 2526.80,398.61 2527.90,392.94 2528.40,386.40"/>
    </edge>
    <edge id=":D0_3" function="internal">
        <lane id=":D0_3_0" index="0" speed="10.36" length="7.16" shape="2528.40,413.60 2529.35,406.95 2529.58,406.57"/>
    </edge>
    <edge id=":D0_16" function="internal">
        <lane id=":D0_16_0" index="0" speed="10.36" length="17.36" shape="2529.58,406.57 2532.20,402.20 2536.95,399.35 2543.60,398.40"/>
    </edge>
    <edge id=":D0_4" function="internal">
        <lane id=":D0_4_0" index="0" speed="7.33" length="11.73" shape="2543.60,408.00 2539.75,408.35 2537.00,409.40 2535.35,411.15 2534.80,413.60"/>
    </edge>
    <edge id=":D0_5" function="internal">
        <lane id=":D0_5_0" index="0" speed="13.89" length="27.43" shape="2543.60,408.00 2534.98,407.50 2528.61,406.40 2522.94,405.30 2516.40,404.80"/>
        <lane id=":D0_5_1" index="1" speed="13.89" length="27.43" shape="2543.60,404.80 2534.98,404.30 2528.61,403.20 2522.94,402.10 2516.40,401.60"/>
    </edge>
    <edge id=":D0_7" function="internal">
        <lane id=":D0_7_0" index="0" speed="10.36" length="7.16" shape="2543.60,401.60 2536.95,400.65 2536.57,400.42"/>
    </edge>
    <edge id=":D0_17" function="internal">
        <lane id=":D0_17_0" index="0" speed="10.36" length="17.36" shape="2536.57,400.42 2532.20,397.80 2529.35,393.05 2528.40,386.40"/>
    </edge>
    <edge id=":D0_8" function="internal">
        <lane id=":D0_8_0" index="0" speed="7.33" length="11.73" shape="2538.00,386.40 2538.35,390.25 2539.40,393.00 2541.15,394.65 2543.60,395.20"/>
    </edge>
    <edge id=":D0_9" function="internal">
        <lane id=":D0_9_0" index="0" speed="13.89" length="27.43" shape="2538.00,386.40 2537.50,395.02 2536.40,401.39 2535.30,407.06 2534.80,413.60"/>
        <lane id=":D0_9_1" index="1" speed="13.89" length="27.43" shape="2534.80,386.40 2534.30,395.02 2533.20,401.39 2532.10,407.06 2531.60,413.60"/>
    </edge>
    <edge id=":D0_11" function="internal">
        <lane id=":D0_11_0" index="0" speed="10.36" length="7.16" shape="2531.60,386.40 2530.65,393.05 2530.42,393.43"/>
    </edge>
    <edge id=":D0_18" function="internal">
        <lane id=":D0_18_0" index="0" speed="10.36" length="17.36" shape="2530.42,393.43 2527.80,397.80 2523.05,400.65 2516.40,401.60"/>
    </edge>
    <edge id=":D0_12" function="internal">
        <lane id=":D0_12_0" index="0" speed="7.33" length="11.73" shape="2516.40,392.00 2520.25,391.65 2523.00,390.60 2524.65,388.85 2525.20,386.40"/>
    </edge>
    <edge id=":D0_13" function="internal">
        <lane id=":D0_13_0" index="0" speed="13.89" length="27.43" shape="2516.40,392.00 2525.02,392.50 2531.39,393.60 2537.06,394.70 2543.60,395.20"/>
        <lane id=":D0_13_1" index="1" speed="13.89" length="27.43" shape="2516.40,395.20 2525.02,395.70 2531.39,396.80 2537.06,397.90 2543.60,398.40"/>
    </edge>
    <edge id=":D0_15" function="internal">
        <lane id=":D0_15_0" index="0" speed="10.36" length="7.16" shape="2516.40,398.40 2523.05,399.35 2523.43,399.58"/>
    </edge>
    <edge id=":D0_19" function="internal">
        <lane id=":D0_19_0" index="0" speed="10.36" length="17.36" shape="2523.43,399.58 2527.80,402.20 2530.65,406.95 2531.60,413.60"/>
    </edge>
    <edge id=":D0C0.620.00_0" function="internal">
        <lane id=":D0C0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1914.00,404.80 1911.54,405.30 1910.00,406.40 1908.46,407.50 1906.00,408.00"/>
        <lane id=":D0C0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1914.00,401.60 1911.54,402.10 1910.00,403.20 1908.46,404.30 1906.00,404.80"/>
        <lane id=":D0C0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1914.00,401.60 1906.00,401.60"/>
    </edge>
    <edge id=":D0D1.620.00_0" function="internal">
        <lane id=":D0D1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="2534.80,1036.00 2535.30,1038.46 2536.40,1040.00 2537.50,1041.54 2538.00,1044.00"/>
        <lane id=":D0D1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="2531.60,1036.00 2532.10,1038.46 2533.20,1040.00 2534.30,1041.54 2534.80,1044.00"/>
        <lane id=":D0D1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="2531.60,1036.00 2531.60,1044.00"/>
    </edge>
    <edge id=":D0E0.620.00_0" function="internal">
        <lane id=":D0E0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="3066.00,395.20 3068.46,394.70 3070.00,393.60 3071.54,392.50 3074.00,392.00"/>
        <lane id=":D0E0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="3066.00,398.40 3068.46,397.90 3070.00,396.80 3071.54,395.70 3074.00,395.20"/>
        <lane id=":D0E0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="3066.00,398.40 3074.00,398.40"/>
    </edge>
    <edge id=":D1_0" function="internal">
        <lane id=":D1_0_0" index="0" speed="7.33" length="11.73" shape="2522.00,1133.60 2521.65,1129.75 2520.60,1127.00 2518.85,1125.35 2516.40,1124.80"/>
    </edge>
    <edge id=":D1_1" function="internal">
        <lane id=":D1_1_0" index="0" speed="13.89" length="27.43" shape="2522.00,1133.60 2522.50,1124.98 2523.60,1118.61 2524.70,1112.94 2525.20,1106.40"/>
        <lane id=":D1_1_1" index="1" speed="13.89" length="27.43" shape="2525.20,1133.60 2525.70,1124.98 2526.80,1118.61 2527.90,1112.94 2528.40,1106.40"/>
    </edge>
    <edge id=":D1_3" function="internal">
        <lane id=":D1_3_0" index="0" speed="10.36" length="7.16" shape="2528.40,1133.60 2529.35,1126.95 2529.58,1126.57"/>
    </edge>
    <edge id=":D1_16" function="internal">
        <lane id=":D1_16_0" index="0" speed="10.36" length="17.36" shape="2529.58,1126.57 2532.20,1122.20 2536.95,1119.35 2543.60,1118.40"/>
    </edge>
    <edge id=":D1_4" function="internal">
        <lane id=":D1_4_0" index="0" speed="7.33" length="11.73" shape="2543.60,1128.00 2539.75,1128.35 2537.00,1129.40 2535.35,1131.15 2534.80,1133.60"/>
    </edge>
    <edge id=":D1_5" function="internal">
        <lane id=":D1_5_0" index="0" speed="13.89" length="27.43" shape="2543.60,1128.00 2534.98,1127.50 2528.61,1126.40 2522.94,1125.30 2516.40,1124.80"/>
        <lane id=":D1_5_1" index="1" speed="13.89" length="27.43" shape="2543.60,1124.80 2534.98,1124.30 2528.61,1123.20 2522.94,1122.10 2516.40,1121.60"/>
    </edge>
    <edge id=":D1_7" function="internal">
        <lane id=":D1_7_0" index="0" speed="10.36" length="7.16" shape="2543.60,1121.60 2536.95,1120.65 2536.57,1120.42"/>
    </edge>
    <edge id=":D1_17" function="internal">
        <lane id=":D1_17_0" index="0" speed="10.36" length="17.36" shape="2536.57,1120.42 2532.20,1117.80 2529.35,1113.05 2528.40,1106.40"/>
    </edge>
    <edge id=":D1_8" function="internal">
        <lane id=":D1_8_0" index="0" speed="7.33" length="11.73" shape="2538.00,1106.40 2538.35,1110.25 2539.40,1113.00 2541.15,1114.65 2543.60,1115.20"/>
    </edge>
    <edge id=":D1_9" function="internal">
        <lane id=":D1_9_0" index="0" speed="13.89" length="27.43" shape="2538.00,1106.40 2537.50,1115.02 2536.40,1121.39 2535.30,1127.06 2534.80,1133.60"/>
        <lane id=":D1_9_1" index="1" speed="13.89" length="27.43" shape="2534.80,1106.40 2534.30,1115.02 2533.20,1121.39 2532.10,1127.06 2531.60,1133.60"/>
    </edge>
    <edge id=":D1_11" function="internal">
        <lane id=":D1_11_0" index="0" speed="10.36" length="7.16" shape="2531.60,1106.40 2530.65,1113.05 2530.42,1113.43"/>
    </edge>
    <edge id=":D1_18" function="internal">
        <lane id=":D1_18_0" index="0" speed="10.36" length="17.36" shape="2530.42,1113.43 2527.80,1117.80 2523.05,1120.65 2516.40,1121.60"/>
    </edge>
    <edge id=":D1_12" function="internal">
        <lane id=":D1_12_0" index="0" speed="7.33" length="11.73" shape="2516.40,1112.00 2520.25,1111.65 2523.00,1110.60 2524.65,1108.85 2525.20,1106.40"/>
    </edge>
    <edge id=":D1_13" function="internal">
        <lane id=":D1_13_0" index="0" speed="13.89" length="27.43" shape="2516.40,1112.00 2525.02,1112.50 2531.39,1113.60 2537.06,1114.70 2543.60,1115.20"/>
        <lane id=":D1_13_1" index="1" speed="13.89" length="27.43" shape="2516.40,1115.20 2525.02,1115.70 2531.39,1116.80 2537.06,1117.90 2543.60,1118.40"/>
    </edge>
    <edge id=":D1_15" function="internal">
        <lane id=":D1_15_0" index="0" speed="10.36" length="7.16" shape="2516.40,1118.40 2523.05,1119.35 2523.43,1119.58"/>
    </edge>
    <edge id=":D1_19" function="internal">
        <lane id=":D1_19_0" index="0" speed="10.36" length="17.36" shape="2523.43,1119.58 2527.80,1122.20 2530.65,1126.95 2531.60,1133.60"/>
    </edge>
    <edge id=":D1C1.620.00_0" function="internal">
        <lane id=":D1C1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="1914.00,1124.80 1911.54,1125.30 1910.00,1126.40 1908.46,1127.50 1906.00,1128.00"/>
        <lane id=":D1C1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="1914.00,1121.60 1911.54,1122.10 1910.00,1123.20 1908.46,1124.30 1906.00,1124.80"/>
        <lane id=":D1C1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="1914.00,1121.60 1906.00,1121.60"/>
    </edge>
    <edge id=":D1D0.620.00_0" function="internal">
        <lane id=":D1D0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="2525.20,484.00 2524.70,481.54 2523.60,480.00 2522.50,478.46 2522.00,476.00"/>
        <lane id=":D1D0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="2528.40,484.00 2527.90,481.54 2526.80,480.00 2525.70,478.46 2525.20,476.00"/>
        <lane id=":D1D0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="2528.40,484.00 2528.40,476.00"/>
    </edge>
    <edge id=":D1E1.620.00_0" function="internal">
        <lane id=":D1E1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="3066.00,1115.20 3068.46,1114.70 3070.00,1113.60 3071.54,1112.50 3074.00,1112.00"/>
        <lane id=":D1E1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="3066.00,1118.40 3068.46,1117.90 3070.00,1116.80 3071.54,1115.70 3074.00,1115.20"/>
        <lane id=":D1E1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="3066.00,1118.40 3074.00,1118.40"/>
    </edge>
    <edge id=":E0_0" function="internal">
        <lane id=":E0_0_0" index="0" speed="7.33" length="11.73" shape="3142.00,413.60 3141.65,409.75 3140.60,407.00 3138.85,405.35 3136.40,404.80"/>
    </edge>
    <edge id=":E0_1" function="internal">
        <lane id=":E0_1_0" index="0" speed="13.89" length="27.43" shape="3142.00,413.60 3142.50,404.98 3143.60,398.61 3144.70,392.94 3145.20,386.40"/>
        <lane id=":E0_1_1" index="1" speed="13.89" length="27.43" shape="3145.20,413.60 3145.70,404.98 3146.80,398.61 3147.90,392.94 3148.40,386.40"/>
    </edge>
    <edge id=":E0_3" function="internal">
        <lane id=":E0_3_0" index="0" speed="10.36" length="7.16" shape="3148.40,413.60 3149.35,406.95 3149.58,406.57"/>
    </edge>
    <edge id=":E0_16" function="internal">
        <lane id=":E0_16_0" index="0" speed="10.36" length="17.36" shape="3149.58,406.57 3152.20,402.20 3156.95,399.35 3163.60,398.40"/>
    </edge>
    <edge id=":E0_4" function="internal">
        <lane id=":E0_4_0" index="0" speed="7.33" length="11.73" shape="3163.60,408.00 3159.75,408.35 3157.00,409.40 3155.35,411.15 3154.80,413.60"/>
    </edge>
    <edge id=":E0_5" function="internal">
        <lane id=":E0_5_0" index="0" speed="13.89" length="27.43" shape="3163.60,408.00 3154.98,407.50 3148.61,406.40 3142.94,405.30 3136.40,404.80"/>
        <lane id=":E0_5_1" index="1" speed="13.89" length="27.43" shape="3163.60,404.80 3154.98,404.30 3148.61,403.20 3142.94,402.10 3136.40,401.60"/>
    </edge>
    <edge id=":E0_7" function="internal">
        <lane id=":E0_7_0" index="0" speed="10.36" length="7.16" shape="3163.60,401.60 3156.95,400.65 3156.57,400.42"/>
    </edge>
    <edge id=":E0_17" function="internal">
        <lane id=":E0_17_0" index="0" speed="10.36" length="17.36" shape="3156.57,400.42 3152.20,397.80 3149.35,393.05 3148.40,386.40"/>
    </edge>
    <edge id=":E0_8" function="internal">
        <lane id=":E0_8_0" index="0" speed="7.33" length="11.73" shape="3158.00,386.40 3158.35,390.25 3159.40,393.00 3161.15,394.65 3163.60,395.20"/>
    </edge>
    <edge id=":E0_9" function="internal">
        <lane id=":E0_9_0" index="0" speed="13.89" length="27.43" shape="3158.00,386.40 3157.50,395.02 3156.40,401.39 3155.30,407.06 3154.80,413.60"/>
        <lane id=":E0_9_1" index="1" speed="13.89" length="27.43" shape="3154.80,386.40 3154.30,395.02 3153.20,401.39 3152.10,407.06 3151.60,413.60"/>
    </edge>
    <edge id=":E0_11" function="internal">
        <lane id=":E0_11_0" index="0" speed="10.36" length="7.16" shape="3151.60,386.40 3150.65,393.05 3150.42,393.43"/>
    </edge>
    <edge id=":E0_18" function="internal">
        <lane id=":E0_18_0" index="0" speed="10.36" length="17.36" shape="3150.42,393.43 3147.80,397.80 3143.05,400.65 3136.40,401.60"/>
    </edge>
    <edge id=":E0_12" function="internal">
        <lane id=":E0_12_0" index="0" speed="7.33" length="11.73" shape="3136.40,392.00 3140.25,391.65 3143.00,390.60 3144.65,388.85 3145.20,386.40"/>
    </edge>
    <edge id=":E0_13" function="internal">
        <lane id=":E0_13_0" index="0" speed="13.89" length="27.43" shape="3136.40,392.00 3145.02,392.50 3151.39,393.60 3157.06,394.70 3163.60,395.20"/>
        <lane id=":E0_13_1" index="1" speed="13.89" length="27.43" shape="3136.40,395.20 3145.02,395.70 3151.39,396.80 3157.06,397.90 3163.60,398.40"/>
    </edge>
    <edge id=":E0_15" function="internal">
        <lane id=":E0_15_0" index="0" speed="10.36" length="7.16" shape="3136.40,398.40 3143.05,399.35 3143.43,399.58"/>
    </edge>
    <edge id=":E0_19" function="internal">
        <lane id=":E0_19_0" index="0" speed="10.36" length="17.36" shape="3143.43,399.58 3147.80,402.20 3150.65,406.95 3151.60,413.60"/>
    </edge>
    <edge id=":E0D0.620.00_0" function="internal">
        <lane id=":E0D0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="2614.00,404.80 2611.54,405.30 2610.00,406.40 2608.46,407.50 2606.00,408.00"/>
        <lane id=":E0D0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="2614.00,401.60 2611.54,402.10 2610.00,403.20 2608.46,404.30 2606.00,404.80"/>
        <lane id=":E0D0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="2614.00,401.60 2606.00,401.60"/>
    </edge>
    <edge id=":E0E1.620.00_0" function="internal">
        <lane id=":E0E1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="3154.80,1036.00 3155.30,1038.46 3156.40,1040.00 3157.50,1041.54 3158.00,1044.00"/>
        <lane id=":E0E1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="3151.60,1036.00 3152.10,1038.46 3153.20,1040.00 3154.30,1041.54 3154.80,1044.00"/>
        <lane id=":E0E1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="3151.60,1036.00 3151.60,1044.00"/>
    </edge>
    <edge id=":E1_0" function="internal">
        <lane id=":E1_0_0" index="0" speed="7.33" length="11.73" shape="3142.00,1133.60 3141.65,1129.75 3140.60,1127.00 3138.85,1125.35 3136.40,1124.80"/>
    </edge>
    <edge id=":E1_1" function="internal">
        <lane id=":E1_1_0" index="0" speed="13.89" length="27.43" shape="3142.00,1133.60 3142.50,1124.98 3143.60,1118.61 3144.70,1112.94 3145.20,1106.40"/>
        <lane id=":E1_1_1" index="1" speed="13.89" length="27.43" shape="3145.20,1133.60 3145.70,1124.98 3146.80,1118.61 3147.90,1112.94 3148.40,1106.40"/>
    </edge>
    <edge id=":E1_3" function="internal">
        <lane id=":E1_3_0" index="0" speed="10.36" length="7.16" shape="3148.40,1133.60 3149.35,1126.95 3149.58,1126.57"/>
    </edge>
    <edge id=":E1_16" function="internal">
        <lane id=":E1_16_0" index="0" speed="10.36" length="17.36" shape="3149.58,1126.57 3152.20,1122.20 3156.95,1119.35 3163.60,1118.40"/>
    </edge>
    <edge id=":E1_4" function="internal">
        <lane id=":E1_4_0" index="0" speed="7.33" length="11.73" shape="3163.60,1128.00 3159.75,1128.35 3157.00,1129.40 3155.35,1131.15 3154.80,1133.60"/>
    </edge>
    <edge id=":E1_5" function="internal">
        <lane id=":E1_5_0" index="0" speed="13.89" length="27.43" shape="3163.60,1128.00 3154.98,1127.50 3148.61,1126.40 3142.94,1125.30 3136.40,1124.80"/>
        <lane id=":E1_5_1" index="1" speed="13.89" length="27.43" shape="3163.60,1124.80 3154.98,1124.30 3148.61,1123.20 3142.94,1122.10 3136.40,1121.60"/>
    </edge>
    <edge id=":E1_7" function="internal">
        <lane id=":E1_7_0" index="0" speed="10.36" length="7.16" shape="3163.60,1121.60 3156.95,1120.65 3156.57,1120.42"/>
    </edge>
    <edge id=":E1_17" function="internal">
        <lane id=":E1_17_0" index="0" speed="10.36" length="17.36" shape="3156.57,1120.42 3152.20,1117.80 3149.35,1113.05 3148.40,1106.40"/>
    </edge>
    <edge id=":E1_8" function="internal">
        <lane id=":E1_8_0" index="0" speed="7.33" length="11.73" shape="3158.00,1106.40 3158.35,1110.25 3159.40,1113.00 3161.15,1114.65 3163.60,1115.20"/>
    </edge>
    <edge id=":E1_9" function="internal">
        <lane id=":E1_9_0" index="0" speed="13.89" length="27.43" shape="3158.00,1106.40 3157.50,1115.02 3156.40,1121.39 3155.30,1127.06 3154.80,1133.60"/>
        <lane id=":E1_9_1" index="1" speed="13.89" length="27.43" shape="3154.80,1106.40 3154.30,1115.02 3153.20,1121.39 3152.10,1127.06 3151.60,1133.60"/>
    </edge>
    <edge id=":E1_11" function="internal">
        <lane id=":E1_11_0" index="0" speed="10.36" length="7.16" shape="3151.60,1106.40 3150.65,1113.05 3150.42,1113.43"/>
    </edge>
    <edge id=":E1_18" function="internal">
        <lane id=":E1_18_0" index="0" speed="10.36" length="17.36" shape="3150.42,1113.43 3147.80,1117.80 3143.05,1120.65 3136.40,1121.60"/>
    </edge>
    <edge id=":E1_12" function="internal">
        <lane id=":E1_12_0" index="0" speed="7.33" length="11.73" shape="3136.40,1112.00 3140.25,1111.65 3143.00,1110.60 3144.65,1108.85 3145.20,1106.40"/>
    </edge>
    <edge id=":E1_13" function="internal">
        <lane id=":E1_13_0" index="0" speed="13.89" length="27.43" shape="3136.40,1112.00 3145.02,1112.50 3151.39,1113.60 3157.06,1114.70 3163.60,1115.20"/>
        <lane id=":E1_13_1" index="1" speed="13.89" length="27.43" shape="3136.40,1115.20 3145.02,1115.70 3151.39,1116.80 3157.06,1117.90 3163.60,1118.40"/>
    </edge>
    <edge id=":E1_15" function="internal">
        <lane id=":E1_15_0" index="0" speed="10.36" length="7.16" shape="3136.40,1118.40 3143.05,1119.35 3143.43,1119.58"/>
    </edge>
    <edge id=":E1_19" function="internal">
        <lane id=":E1_19_0" index="0" speed="10.36" length="17.36" shape="3143.43,1119.58 3147.80,1122.20 3150.65,1126.95 3151.60,1133.60"/>
    </edge>
    <edge id=":E1D1.620.00_0" function="internal">
        <lane id=":E1D1.620.00_0_0" index="0" speed="13.89" length="8.54" shape="2614.00,1124.80 2611.54,1125.30 2610.00,1126.40 2608.46,1127.50 2606.00,1128.00"/>
        <lane id=":E1D1.620.00_0_1" index="1" speed="13.89" length="8.54" shape="2614.00,1121.60 2611.54,1122.10 2610.00,1123.20 2608.46,1124.30 2606.00,1124.80"/>
        <lane id=":E1D1.620.00_0_2" index="2" speed="13.89" length="8.54" shape="2614.00,1121.60 2606.00,1121.60"/>
    </edge>
    <edge id=":E1E0.620.00_0" function="internal">
        <lane id=":E1E0.620.00_0_0" index="0" speed="13.89" length="8.54" shape="3145.20,484.00 3144.70,481.54 3143.60,480.00 3142.50,478.46 3142.00,476.00"/>
        <lane id=":E1E0.620.00_0_1" index="1" speed="13.89" length="8.54" shape="3148.40,484.00 3147.90,481.54 3146.80,480.00 3145.70,478.46 3145.20,476.00"/>
        <lane id=":E1E0.620.00_0_2" index="2" speed="13.89" length="8.54" shape="3148.40,484.00 3148.40,476.00"/>
    </edge>
    <edge id=":bottom0A0.320.00_0" function="internal">
        <lane id=":bottom0A0.320.00_0_0" index="0" speed="13.89" length="8.54" shape="404.80,316.00 405.30,318.46 406.40,320.00 407.50,321.54 408.00,324.00"/>
        <lane id=":bottom0A0.320.00_0_1" index="1" speed="13.89" length="8.54" shape="401.60,316.00 402.10,318.46 403.20,320.00 404.30,321.54 404.80,324.00"/>
        <lane id=":bottom0A0.320.00_0_2" index="2" speed="13.89" length="8.54" shape="401.60,316.00 401.60,324.00"/>
    </edge>
    <edge id=":bottom1B0.320.00_0" function="internal">
        <lane id=":bottom1B0.320.00_0_0" index="0" speed="13.89" length="8.54" shape="1054.80,316.00 1055.30,318.46 1056.40,320.00 1057.50,321.54 1058.00,324.00"/>
        <lane id=":bottom1B0.320.00_0_1" index="1" speed="13.89" length="8.54" shape="1051.60,316.00 1052.10,318.46 1053.20,320.00 1054.30,321.54 1054.80,324.00"/>
        <lane id=":bottom1B0.320.00_0_2" index="2" speed="13.89" length="8.54" shape="1051.60,316.00 1051.60,324.00"/>
    </edge>
    <edge id=":bottom2C0.320.00_0" function="internal">
        <lane id=":bottom2C0.320.00_0_0" index="0" speed="13.89" length="8.54" shape="1834.80,316.00 1835.30,318.46 1836.40,320.00 1837.50,321.54 1838.00,324.00"/>
        <lane id=":bottom2C0.320.00_0_1" index="1" speed="13.89" length="8.54" shape="1831.60,316.00 1832.10,318.46 1833.20,320.00 1834.30,321.54 1834.80,324.00"/>
        <lane id=":bottom2C0.320.00_0_2" index="2" speed="13.89" length="8.54" shape="1831.60,316.00 1831.60,324.00"/>
    </edge>
    <edge id=":bottom3D0.320.00_0" function="internal">
        <lane id=":bottom3D0.320.00_0_0" index="0" speed="13.89" length="8.54" shape="2534.80,316.00 2535.30,318.46 2536.40,320.00 2537.50,321.54 2538.00,324.00"/>
        <lane id=":bottom3D0.320.00_0_1" index="1" speed="13.89" length="8.54" shape="2531.60,316.00 2532.10,318.46 2533.20,320.00 2534.30,321.54 2534.80,324.00"/>
        <lane id=":bottom3D0.320.00_0_2" index="2" speed="13.89" length="8.54" shape="2531.60,316.00 2531.60,324.00"/>
    </edge>
    <edge id=":bottom4E0.320.00_0" function="internal">
        <lane id=":bottom4E0.320.00_0_0" index="0" speed="13.89" length="8.54" shape="3154.80,316.00 3155.30,318.46 3156.40,320.00 3157.50,321.54 3158.00,324.00"/>
        <lane id=":bottom4E0.320.00_0_1" index="1" speed="13.89" length="8.54" shape="3151.60,316.00 3152.10,318.46 3153.20,320.00 3154.30,321.54 3154.80,324.00"/>
        <lane id=":bottom4E0.320.00_0_2" index="2" speed="13.89" length="8.54" shape="3151.60,316.00 3151.60,324.00"/>
    </edge>
    <edge id=":left0A0.320.00_0" function="internal">
        <lane id=":left0A0.320.00_0_0" index="0" speed="13.89" length="8.54" shape="316.00,395.20 318.46,394.70 320.00,393.60 321.54,392.50 324.00,392.00"/>
        <lane id=":left0A0.320.00_0_1" index="1" speed="13.89" length="8.54" shape="316.00,398.40 318.46,397.90 320.00,396.80 321.54,395.70 324.00,395.20"/>
        <lane id=":left0A0.320.00_0_2" index="2" speed="13.89" length="8.54" shape="316.00,398.40 324.00,398.40"/>
    </edge>
    <edge id=":left1A1.320.00_0" function="internal">
        <lane id=":left1A1.320.00_0_0" index="0" speed="13.89" length="8.54" shape="316.00,1115.20 318.46,1114.70 320.00,1113.60 321.54,1112.50 324.00,1112.00"/>
        <lane id=":left1A1.320.00_0_1" index="1" speed="13.89" length="8.54" shape="316.00,1118.40 318.46,1117.90 320.00,1116.80 321.54,1115.70 324.00,1115.20"/>
        <lane id=":left1A1.320.00_0_2" index="2" speed="13.89" length="8.54" shape="316.00,1118.40 324.00,1118.40"/>
    </edge>
    <edge id=":right0E0.320.00_0" function="internal">
        <lane id=":right0E0.320.00_0_0" index="0" speed="13.89" length="8.54" shape="3234.00,404.80 3231.54,405.30 3230.00,406.40 3228.46,407.50 3226.00,408.00"/>
        <lane id=":right0E0.320.00_0_1" index="1" speed="13.89" length="8.54" shape="3234.00,401.60 3231.54,402.10 3230.00,403.20 3228.46,404.30 3226.00,404.80"/>
        <lane id=":right0E0.320.00_0_2" index="2" speed="13.89" length="8.54" shape="3234.00,401.60 3226.00,401.60"/>
    </edge>
    <edge id=":right1E1.320.00_0" function="internal">
        <lane id=":right1E1.320.00_0_0" index="0" speed="13.89" length="8.54" shape="3234.00,1124.80 3231.54,1125.30 3230.00,1126.40 3228.46,1127.50 3226.00,1128.00"/>
        <lane id=":right1E1.320.00_0_1" index="1" speed="13.89" length="8.54" shape="3234.00,1121.60 3231.54,1122.10 3230.00,1123.20 3228.46,1124.30 3226.00,1124.80"/>
        <lane id=":right1E1.320.00_0_2" index="2" speed="13.89" length="8.54" shape="3234.00,1121.60 3226.00,1121.60"/>
    </edge>
    <edge id=":top0A1.320.00_0" function="internal">
        <lane id=":top0A1.320.00_0_0" index="0" speed="13.89" length="8.54" shape="395.20,1204.00 394.70,1201.54 393.60,1200.00 392.50,1198.46 392.00,1196.00"/>
        <lane id=":top0A1.320.00_0_1" index="1" speed="13.89" length="8.54" shape="398.40,1204.00 397.90,1201.54 396.80,1200.00 395.70,1198.46 395.20,1196.00"/>
        <lane id=":top0A1.320.00_0_2" index="2" speed="13.89" length="8.54" shape="398.40,1204.00 398.40,1196.00"/>
    </edge>
    <edge id=":top1B1.320.00_0" function="internal">
        <lane id=":top1B1.320.00_0_0" index="0" speed="13.89" length="8.54" shape="1045.20,1204.00 1044.70,1201.54 1043.60,1200.00 1042.50,1198.46 1042.00,1196.00"/>
        <lane id=":top1B1.320.00_0_1" index="1" speed="13.89" length="8.54" shape="1048.40,1204.00 1047.90,1201.54 1046.80,1200.00 1045.70,1198.46 1045.20,1196.00"/>
        <lane id=":top1B1.320.00_0_2" index="2" speed="13.89" length="8.54" shape="1048.40,1204.00 1048.40,1196.00"/>
    </edge>
    <edge id=":top2C1.320.00_0" function="internal">
        <lane id=":top2C1.320.00_0_0" index="0" speed="13.89" length="8.54" shape="1825.20,1204.00 1824.70,1201.54 1823.60,1200.00 1822.50,1198.46 1822.00,1196.00"/>
        <lane id=":top2C1.320.00_0_1" index="1" speed="13.89" length="8.54" shape="1828.40,1204.00 1827.90,1201.54 1826.80,1200.00 1825.70,1198.46 1825.20,1196.00"/>
        <lane id=":top2C1.320.00_0_2" index="2" speed="13.89" length="8.54" shape="1828.40,1204.00 1828.40,1196.00"/>
    </edge>
    <edge id=":top3D1.320.00_0" function="internal">
        <lane id=":top3D1.320.00_0_0" index="0" speed="13.89" length="8.54" shape="2525.20,1204.00 2524.70,1201.54 2523.60,1200.00 2522.50,1198.46 2522.00,1196.00"/>
        <lane id=":top3D1.320.00_0_1" index="1" speed="13.89" length="8.54" shape="2528.40,1204.00 2527.90,1201.54 2526.80,1200.00 2525.70,1198.46 2525.20,1196.00"/>
        <lane id=":top3D1.320.00_0_2" index="2" speed="13.89" length="8.54" shape="2528.40,1204.00 2528.40,1196.00"/>
    </edge>
    <edge id=":top4E1.320.00_0" function="internal">
        <lane id=":top4E1.320.00_0_0" index="0" speed="13.89" length="8.54" shape="3145.20,1204.00 3144.70,1201.54 3143.60,1200.00 3142.50,1198.46 3142.00,1196.00"/>
        <lane id=":top4E1.320.00_0_1" index="1" speed="13.89" length="8.54" shape="3148.40,1204.00 3147.90,1201.54 3146.80,1200.00 3145.70,1198.46 3145.20,1196.00"/>
        <lane id=":top4E1.320.00_0_2" index="2" speed="13.89" length="8.54" shape="3148.40,1204.00 3148.40,1196.00"/>
    </edge>

    <edge id="A0A1" from="A0" to="A0A1.620.00" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="622.40" shape="404.80,413.60 404.80,1036.00"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="622.40" shape="401.60,413.60 401.60,1036.00"/>
    </edge>
    <edge id="A0A1.620.00" from="A0A1.620.00" to="A1" priority="-1">
        <lane id="A0A1.620.00_0" index="0" speed="13.89" length="62.40" shape="408.00,1044.00 408.00,1106.40"/>
        <lane id="A0A1.620.00_1" index="1" speed="13.89" length="62.40" shape="404.80,1044.00 404.80,1106.40"/>
        <lane id="A0A1.620.00_2" index="2" speed="13.89" length="62.40" shape="401.60,1044.00 401.60,1106.40"/>
    </edge>
    <edge id="A0B0" from="A0" to="A0B0.620.00" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="552.40" shape="413.60,395.20 966.00,395.20"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="552.40" shape="413.60,398.40 966.00,398.40"/>
    </edge>
    <edge id="A0B0.620.00" from="A0B0.620.00" to="B0" priority="-1">
        <lane id="A0B0.620.00_0" index="0" speed="13.89" length="62.40" shape="974.00,392.00 1036.40,392.00"/>
        <lane id="A0B0.620.00_1" index="1" speed="13.89" length="62.40" shape="974.00,395.20 1036.40,395.20"/>
        <lane id="A0B0.620.00_2" index="2" speed="13.89" length="62.40" shape="974.00,398.40 1036.40,398.40"/>
    </edge>
    <edge id="A0bottom0" from="A0" to="bottom0" priority="-1">
        <lane id="A0bottom0_0" index="0" speed="13.89" length="386.40" shape="395.20,386.40 395.20,0.00"/>
        <lane id="A0bottom0_1" index="1" speed="13.89" length="386.40" shape="398.40,386.40 398.40,0.00"/>
    </edge>
    <edge id="A0left0" from="A0" to="left0" priority="-1">
        <lane id="A0left0_0" index="0" speed="13.89" length="386.40" shape="386.40,404.80 0.00,404.80"/>
        <lane id="A0left0_1" index="1" speed="13.89" length="386.40" shape="386.40,401.60 0.00,401.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A1A0.620.00" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="622.40" shape="395.20,1106.40 395.20,484.00"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="622.40" shape="398.40,1106.40 398.40,484.00"/>
    </edge>
    <edge id="A1A0.620.00" from="A1A0.620.00" to="A0" priority="-1">
        <lane id="A1A0.620.00_0" index="0" speed="13.89" length="62.40" shape="392.00,476.00 392.00,413.60"/>
        <lane id="A1A0.620.00_1" index="1" speed="13.89" length="62.40" shape="395.20,476.00 395.20,413.60"/>
        <lane id="A1A0.620.00_2" index="2" speed="13.89" length="62.40" shape="398.40,476.00 398.40,413.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="A1B1.620.00" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="552.40" shape="413.60,1115.20 966.00,1115.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="552.40" shape="413.60,1118.40 966.00,1118.40"/>
    </edge>
    <edge id="A1B1.620.00" from="A1B1.620.00" to="B1" priority="-1">
        <lane id="A1B1.620.00_0" index="0" speed="13.89" length="62.40" shape="974.00,1112.00 1036.40,1112.00"/>
        <lane id="A1B1.620.00_1" index="1" speed="13.89" length="62.40" shape="974.00,1115.20 1036.40,1115.20"/>
        <lane id="A1B1.620.00_2" index="2" speed="13.89" length="62.40" shape="974.00,1118.40 1036.40,1118.40"/>
    </edge>
    <edge id="A1left1" from="A1" to="left1" priority="-1">
        <lane id="A1left1_0" index="0" speed="13.89" length="386.40" shape="386.40,1124.80 0.00,1124.80"/>
        <lane id="A1left1_1" index="1" speed="13.89" length="386.40" shape="386.40,1121.60 0.00,1121.60"/>
    </edge>
    <edge id="A1top0" from="A1" to="top0" priority="-1">
        <lane id="A1top0_0" index="0" speed="13.89" length="386.40" shape="404.80,1133.60 404.80,1520.00"/>
        <lane id="A1top0_1" index="1" speed="13.89" length="386.40" shape="401.60,1133.60 401.60,1520.00"/>
    </edge>
    <edge id="B0A0" from="B0" to="B0A0.620.00" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="552.40" shape="1036.40,404.80 484.00,404.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="552.40" shape="1036.40,401.60 484.00,401.60"/>
    </edge>
    <edge id="B0A0.620.00" from="B0A0.620.00" to="A0" priority="-1">
        <lane id="B0A0.620.00_0" index="0" speed="13.89" length="62.40" shape="476.00,408.00 413.60,408.00"/>
        <lane id="B0A0.620.00_1" index="1" speed="13.89" length="62.40" shape="476.00,404.80 413.60,404.80"/>
        <lane id="B0A0.620.00_2" index="2" speed="13.89" length="62.40" shape="476.00,401.60 413.60,401.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B0B1.620.00" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="622.40" shape="1054.80,413.60 1054.80,1036.00"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="622.40" shape="1051.60,413.60 1051.60,1036.00"/>
    </edge>
    <edge id="B0B1.620.00" from="B0B1.620.00" to="B1" priority="-1">
        <lane id="B0B1.620.00_0" index="0" speed="13.89" length="62.40" shape="1058.00,1044.00 1058.00,1106.40"/>
        <lane id="B0B1.620.00_1" index="1" speed="13.89" length="62.40" shape="1054.80,1044.00 1054.80,1106.40"/>
        <lane id="B0B1.620.00_2" index="2" speed="13.89" length="62.40" shape="1051.60,1044.00 1051.60,1106.40"/>
    </edge>
    <edge id="B0C0" from="B0" to="B0C0.620.00" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="682.40" shape="1063.60,395.20 1746.00,395.20"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="682.40" shape="1063.60,398.40 1746.00,398.40"/>
    </edge>
    <edge id="B0C0.620.00" from="B0C0.620.00" to="C0" priority="-1">
        <lane id="B0C0.620.00_0" index="0" speed="13.89" length="62.40" shape="1754.00,392.00 1816.40,392.00"/>
        <lane id="B0C0.620.00_1" index="1" speed="13.89" length="62.40" shape="1754.00,395.20 1816.40,395.20"/>
        <lane id="B0C0.620.00_2" index="2" speed="13.89" length="62.40" shape="1754.00,398.40 1816.40,398.40"/>
    </edge>
    <edge id="B0bottom1" from="B0" to="bottom1" priority="-1">
        <lane id="B0bottom1_0" index="0" speed="13.89" length="386.40" shape="1045.20,386.40 1045.20,0.00"/>
        <lane id="B0bottom1_1" index="1" speed="13.89" length="386.40" shape="1048.40,386.40 1048.40,0.00"/>
    </edge>
    <edge id="B1A1" from="B1" to="B1A1.620.00" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="552.40" shape="1036.40,1124.80 484.00,1124.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="552.40" shape="1036.40,1121.60 484.00,1121.60"/>
    </edge>
    <edge id="B1A1.620.00" from="B1A1.620.00" to="A1" priority="-1">
        <lane id="B1A1.620.00_0" index="0" speed="13.89" length="62.40" shape="476.00,1128.00 413.60,1128.00"/>
        <lane id="B1A1.620.00_1" index="1" speed="13.89" length="62.40" shape="476.00,1124.80 413.60,1124.80"/>
        <lane id="B1A1.620.00_2" index="2" speed="13.89" length="62.40" shape="476.00,1121.60 413.60,1121.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B1B0.620.00" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="622.40" shape="1045.20,1106.40 1045.20,484.00"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="622.40" shape="1048.40,1106.40 1048.40,484.00"/>
    </edge>
    <edge id="B1B0.620.00" from="B1B0.620.00" to="B0" priority="-1">
        <lane id="B1B0.620.00_0" index="0" speed="13.89" length="62.40" shape="1042.00,476.00 1042.00,413.60"/>
        <lane id="B1B0.620.00_1" index="1" speed="13.89" length="62.40" shape="1045.20,476.00 1045.20,413.60"/>
        <lane id="B1B0.620.00_2" index="2" speed="13.89" length="62.40" shape="1048.40,476.00 1048.40,413.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="B1C1.620.00" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="682.40" shape="1063.60,1115.20 1746.00,1115.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="682.40" shape="1063.60,1118.40 1746.00,1118.40"/>
    </edge>
    <edge id="B1C1.620.00" from="B1C1.620.00" to="C1" priority="-1">
        <lane id="B1C1.620.00_0" index="0" speed="13.89" length="62.40" shape="1754.00,1112.00 1816.40,1112.00"/>
        <lane id="B1C1.620.00_1" index="1" speed="13.89" length="62.40" shape="1754.00,1115.20 1816.40,1115.20"/>
        <lane id="B1C1.620.00_2" index="2" speed="13.89" length="62.40" shape="1754.00,1118.40 1816.40,1118.40"/>
    </edge>
    <edge id="B1top1" from="B1" to="top1" priority="-1">
        <lane id="B1top1_0" index="0" speed="13.89" length="386.40" shape="1054.80,1133.60 1054.80,1520.00"/>
        <lane id="B1top1_1" index="1" speed="13.89" length="386.40" shape="1051.60,1133.60 1051.60,1520.00"/>
    </edge>
    <edge id="C0B0" from="C0" to="C0B0.620.00" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="682.40" shape="1816.40,404.80 1134.00,404.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="682.40" shape="1816.40,401.60 1134.00,401.60"/>
    </edge>
    <edge id="C0B0.620.00" from="C0B0.620.00" to="B0" priority="-1">
        <lane id="C0B0.620.00_0" index="0" speed="13.89" length="62.40" shape="1126.00,408.00 1063.60,408.00"/>
        <lane id="C0B0.620.00_1" index="1" speed="13.89" length="62.40" shape="1126.00,404.80 1063.60,404.80"/>
        <lane id="C0B0.620.00_2" index="2" speed="13.89" length="62.40" shape="1126.00,401.60 1063.60,401.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C0C1.620.00" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="622.40" shape="1834.80,413.60 1834.80,1036.00"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="622.40" shape="1831.60,413.60 1831.60,1036.00"/>
    </edge>
    <edge id="C0C1.620.00" from="C0C1.620.00" to="C1" priority="-1">
        <lane id="C0C1.620.00_0" index="0" speed="13.89" length="62.40" shape="1838.00,1044.00 1838.00,1106.40"/>
        <lane id="C0C1.620.00_1" index="1" speed="13.89" length="62.40" shape="1834.80,1044.00 1834.80,1106.40"/>
        <lane id="C0C1.620.00_2" index="2" speed="13.89" length="62.40" shape="1831.60,1044.00 1831.60,1106.40"/>
    </edge>
    <edge id="C0D0" from="C0" to="C0D0.620.00" priority="-1">
        <lane id="C0D0_0" index="0" speed="13.89" length="602.40" shape="1843.60,395.20 2446.00,395.20"/>
        <lane id="C0D0_1" index="1" speed="13.89" length="602.40" shape="1843.60,398.40 2446.00,398.40"/>
    </edge>
    <edge id="C0D0.620.00" from="C0D0.620.00" to="D0" priority="-1">
        <lane id="C0D0.620.00_0" index="0" speed="13.89" length="62.40" shape="2454.00,392.00 2516.40,392.00"/>
        <lane id="C0D0.620.00_1" index="1" speed="13.89" length="62.40" shape="2454.00,395.20 2516.40,395.20"/>
        <lane id="C0D0.620.00_2" index="2" speed="13.89" length="62.40" shape="2454.00,398.40 2516.40,398.40"/>
    </edge>
    <edge id="C0bottom2" from="C0" to="bottom2" priority="-1">
        <lane id="C0bottom2_0" index="0" speed="13.89" length="386.40" shape="1825.20,386.40 1825.20,0.00"/>
        <lane id="C0bottom2_1" index="1" speed="13.89" length="386.40" shape="1828.40,386.40 1828.40,0.00"/>
    </edge>
    <edge id="C1B1" from="C1" to="C1B1.620.00" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="682.40" shape="1816.40,1124.80 1134.00,1124.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="682.40" shape="1816.40,1121.60 1134.00,1121.60"/>
    </edge>
    <edge id="C1B1.620.00" from="C1B1.620.00" to="B1" priority="-1">
        <lane id="C1B1.620.00_0" index="0" speed="13.89" length="62.40" shape="1126.00,1128.00 1063.60,1128.00"/>
        <lane id="C1B1.620.00_1" index="1" speed="13.89" length="62.40" shape="1126.00,1124.80 1063.60,1124.80"/>
        <lane id="C1B1.620.00_2" index="2" speed="13.89" length="62.40" shape="1126.00,1121.60 1063.60,1121.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C1C0.620.00" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="622.40" shape="1825.20,1106.40 1825.20,484.00"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="622.40" shape="1828.40,1106.40 1828.40,484.00"/>
    </edge>
    <edge id="C1C0.620.00" from="C1C0.620.00" to="C0" priority="-1">
        <lane id="C1C0.620.00_0" index="0" speed="13.89" length="62.40" shape="1822.00,476.00 1822.00,413.60"/>
        <lane id="C1C0.620.00_1" index="1" speed="13.89" length="62.40" shape="1825.20,476.00 1825.20,413.60"/>
        <lane id="C1C0.620.00_2" index="2" speed="13.89" length="62.40" shape="1828.40,476.00 1828.40,413.60"/>
    </edge>
    <edge id="C1D1" from="C1" to="C1D1.620.00" priority="-1">
        <lane id="C1D1_0" index="0" speed="13.89" length="602.40" shape="1843.60,1115.20 2446.00,1115.20"/>
        <lane id="C1D1_1" index="1" speed="13.89" length="602.40" shape="1843.60,1118.40 2446.00,1118.40"/>
    </edge>
    <edge id="C1D1.620.00" from="C1D1.620.00" to="D1" priority="-1">
        <lane id="C1D1.620.00_0" index="0" speed="13.89" length="62.40" shape="2454.00,1112.00 2516.40,1112.00"/>
        <lane id="C1D1.620.00_1" index="1" speed="13.89" length="62.40" shape="2454.00,1115.20 2516.40,1115.20"/>
        <lane id="C1D1.620.00_2" index="2" speed="13.89" length="62.40" shape="2454.00,1118.40 2516.40,1118.40"/>
    </edge>
    <edge id="C1top2" from="C1" to="top2" priority="-1">
        <lane id="C1top2_0" index="0" speed="13.89" length="386.40" shape="1834.80,1133.60 1834.80,1520.00"/>
        <lane id="C1top2_1" index="1" speed="13.89" length="386.40" shape="1831.60,1133.60 1831.60,1520.00"/>
    </edge>
    <edge id="D0C0" from="D0" to="D0C0.620.00" priority="-1">
        <lane id="D0C0_0" index="0" speed="13.89" length="602.40" shape="2516.40,404.80 1914.00,404.80"/>
        <lane id="D0C0_1" index="1" speed="13.89" length="602.40" shape="2516.40,401.60 1914.00,401.60"/>
    </edge>
    <edge id="D0C0.620.00" from="D0C0.620.00" to="C0" priority="-1">
        <lane id="D0C0.620.00_0" index="0" speed="13.89" length="62.40" shape="1906.00,408.00 1843.60,408.00"/>
        <lane id="D0C0.620.00_1" index="1" speed="13.89" length="62.40" shape="1906.00,404.80 1843.60,404.80"/>
        <lane id="D0C0.620.00_2" index="2" speed="13.89" length="62.40" shape="1906.00,401.60 1843.60,401.60"/>
    </edge>
    <edge id="D0D1" from="D0" to="D0D1.620.00" priority="-1">
        <lane id="D0D1_0" index="0" speed="13.89" length="622.40" shape="2534.80,413.60 2534.80,1036.00"/>
        <lane id="D0D1_1" index="1" speed="13.89" length="622.40" shape="2531.60,413.60 2531.60,1036.00"/>
    </edge>
    <edge id="D0D1.620.00" from="D0D1.620.00" to="D1" priority="-1">
        <lane id="D0D1.620.00_0" index="0" speed="13.89" length="62.40" shape="2538.00,1044.00 2538.00,1106.40"/>
        <lane id="D0D1.620.00_1" index="1" speed="13.89" length="62.40" shape="2534.80,1044.00 2534.80,1106.40"/>
        <lane id="D0D1.620.00_2" index="2" speed="13.89" length="62.40" shape="2531.60,1044.00 2531.60,1106.40"/>
    </edge>
    <edge id="D0E0" from="D0" to="D0E0.620.00" priority="-1">
        <lane id="D0E0_0" index="0" speed="13.89" length="522.40" shape="2543.60,395.20 3066.00,395.20"/>
        <lane id="D0E0_1" index="1" speed="13.89" length="522.40" shape="2543.60,398.40 3066.00,398.40"/>
    </edge>
    <edge id="D0E0.620.00" from="D0E0.620.00" to="E0" priority="-1">
        <lane id="D0E0.620.00_0" index="0" speed="13.89" length="62.40" shape="3074.00,392.00 3136.40,392.00"/>
        <lane id="D0E0.620.00_1" index="1" speed="13.89" length="62.40" shape="3074.00,395.20 3136.40,395.20"/>
        <lane id="D0E0.620.00_2" index="2" speed="13.89" length="62.40" shape="3074.00,398.40 3136.40,398.40"/>
    </edge>
    <edge id="D0bottom3" from="D0" to="bottom3" priority="-1">
        <lane id="D0bottom3_0" index="0" speed="13.89" length="386.40" shape="2525.20,386.40 2525.20,0.00"/>
        <lane id="D0bottom3_1" index="1" speed="13.89" length="386.40" shape="2528.40,386.40 2528.40,0.00"/>
    </edge>
    <edge id="D1C1" from="D1" to="D1C1.620.00" priority="-1">
        <lane id="D1C1_0" index="0" speed="13.89" length="602.40" shape="2516.40,1124.80 1914.00,1124.80"/>
        <lane id="D1C1_1" index="1" speed="13.89" length="602.40" shape="2516.40,1121.60 1914.00,1121.60"/>
    </edge>
    <edge id="D1C1.620.00" from="D1C1.620.00" to="C1" priority="-1">
        <lane id="D1C1.620.00_0" index="0" speed="13.89" length="62.40" shape="1906.00,1128.00 1843.60,1128.00"/>
        <lane id="D1C1.620.00_1" index="1" speed="13.89" length="62.40" shape="1906.00,1124.80 1843.60,1124.80"/>
        <lane id="D1C1.620.00_2" index="2" speed="13.89" length="62.40" shape="1906.00,1121.60 1843.60,1121.60"/>
    </edge>
    <edge id="D1D0" from="D1" to="D1D0.620.00" priority="-1">
        <lane id="D1D0_0" index="0" speed="13.89" length="622.40" shape="2525.20,1106.40 2525.20,484.00"/>
        <lane id="D1D0_1" index="1" speed="13.89" length="622.40" shape="2528.40,1106.40 2528.40,484.00"/>
    </edge>
    <edge id="D1D0.620.00" from="D1D0.620.00" to="D0" priority="-1">
        <lane id="D1D0.620.00_0" index="0" speed="13.89" length="62.40" shape="2522.00,476.00 2522.00,413.60"/>
        <lane id="D1D0.620.00_1" index="1" speed="13.89" length="62.40" shape="2525.20,476.00 2525.20,413.60"/>
        <lane id="D1D0.620.00_2" index="2" speed="13.89" length="62.40" shape="2528.40,476.00 2528.40,413.60"/>
    </edge>
    <edge id="D1E1" from="D1" to="D1E1.620.00" priority="-1">
        <lane id="D1E1_0" index="0" speed="13.89" length="522.40" shape="2543.60,1115.20 3066.00,1115.20"/>
        <lane id="D1E1_1" index="1" speed="13.89" length="522.40" shape="2543.60,1118.40 3066.00,1118.40"/>
    </edge>
    <edge id="D1E1.620.00" from="D1E1.620.00" to="E1" priority="-1">
        <lane id="D1E1.620.00_0" index="0" speed="13.89" length="62.40" shape="3074.00,1112.00 3136.40,1112.00"/>
        <lane id="D1E1.620.00_1" index="1" speed="13.89" length="62.40" shape="3074.00,1115.20 3136.40,1115.20"/>
        <lane id="D1E1.620.00_2" index="2" speed="13.89" length="62.40" shape="3074.00,1118.40 3136.40,1118.40"/>
    </edge>
    <edge id="D1top3" from="D1" to="top3" priority="-1">
        <lane id="D1top3_0" index="0" speed="13.89" length="386.40" shape="2534.80,1133.60 2534.80,1520.00"/>
        <lane id="D1top3_1" index="1" speed="13.89" length="386.40" shape="2531.60,1133.60 2531.60,1520.00"/>
    </edge>
    <edge id="E0D0" from="E0" to="E0D0.620.00" priority="-1">
        <lane id="E0D0_0" index="0" speed="13.89" length="522.40" shape="3136.40,404.80 2614.00,404.80"/>
        <lane id="E0D0_1" index="1" speed="13.89" length="522.40" shape="3136.40,401.60 2614.00,401.60"/>
    </edge>
    <edge id="E0D0.620.00" from="E0D0.620.00" to="D0" priority="-1">
        <lane id="E0D0.620.00_0" index="0" speed="13.89" length="62.40" shape="2606.00,408.00 2543.60,408.00"/>
        <lane id="E0D0.620.00_1" index="1" speed="13.89" length="62.40" shape="2606.00,404.80 2543.60,404.80"/>
        <lane id="E0D0.620.00_2" index="2" speed="13.89" length="62.40" shape="2606.00,401.60 2543.60,401.60"/>
    </edge>
    <edge id="E0E1" from="E0" to="E0E1.620.00" priority="-1">
        <lane id="E0E1_0" index="0" speed="13.89" length="622.40" shape="3154.80,413.60 3154.80,1036.00"/>
        <lane id="E0E1_1" index="1" speed="13.89" length="622.40" shape="3151.60,413.60 3151.60,1036.00"/>
    </edge>
    <edge id="E0E1.620.00" from="E0E1.620.00" to="E1" priority="-1">
        <lane id="E0E1.620.00_0" index="0" speed="13.89" length="62.40" shape="3158.00,1044.00 3158.00,1106.40"/>
        <lane id="E0E1.620.00_1" index="1" speed="13.89" length="62.40" shape="3154.80,1044.00 3154.80,1106.40"/>
        <lane id="E0E1.620.00_2" index="2" speed="13.89" length="62.40" shape="3151.60,1044.00 3151.60,1106.40"/>
    </edge>
    <edge id="E0bottom4" from="E0" to="bottom4" priority="-1">
        <lane id="E0bottom4_0" index="0" speed="13.89" length="386.40" shape="3145.20,386.40 3145.20,0.00"/>
        <lane id="E0bottom4_1" index="1" speed="13.89" length="386.40" shape="3148.40,386.40 3148.40,0.00"/>
    </edge>
    <edge id="E0right0" from="E0" to="right0" priority="-1">
        <lane id="E0right0_0" index="0" speed="13.89" length="386.40" shape="3163.60,395.20 3550.00,395.20"/>
        <lane id="E0right0_1" index="1" speed="13.89" length="386.40" shape="3163.60,398.40 3550.00,398.40"/>
    </edge>
    <edge id="E1D1" from="E1" to="E1D1.620.00" priority="-1">
        <lane id="E1D1_0" index="0" speed="13.89" length="522.40" shape="3136.40,1124.80 2614.00,1124.80"/>
        <lane id="E1D1_1" index="1" speed="13.89" length="522.40" shape="3136.40,1121.60 2614.00,1121.60"/>
    </edge>
    <edge id="E1D1.620.00" from="E1D1.620.00" to="D1" priority="-1">
        <lane id="E1D1.620.00_0" index="0" speed="13.89" length="62.40" shape="2606.00,1128.00 2543.60,1128.00"/>
        <lane id="E1D1.620.00_1" index="1" speed="13.89" length="62.40" shape="2606.00,1124.80 2543.60,1124.80"/>
        <lane id="E1D1.620.00_2" index="2" speed="13.89" length="62.40" shape="2606.00,1121.60 2543.60,1121.60"/>
    </edge>
    <edge id="E1E0" from="E1" to="E1E0.620.00" priority="-1">
        <lane id="E1E0_0" index="0" speed="13.89" length="622.40" shape="3145.20,1106.40 3145.20,484.00"/>
        <lane id="E1E0_1" index="1" speed="13.89" length="622.40" shape="3148.40,1106.40 3148.40,484.00"/>
    </edge>
    <edge id="E1E0.620.00" from="E1E0.620.00" to="E0" priority="-1">
        <lane id="E1E0.620.00_0" index="0" speed="13.89" length="62.40" shape="3142.00,476.00 3142.00,413.60"/>
        <lane id="E1E0.620.00_1" index="1" speed="13.89" length="62.40" shape="3145.20,476.00 3145.20,413.60"/>
        <lane id="E1E0.620.00_2" index="2" speed="13.89" length="62.40" shape="3148.40,476.00 3148.40,413.60"/>
    </edge>
    <edge id="E1right1" from="E1" to="right1" priority="-1">
        <lane id="E1right1_0" index="0" speed="13.89" length="386.40" shape="3163.60,1115.20 3550.00,1115.20"/>
        <lane id="E1right1_1" index="1" speed="13.89" length="386.40" shape="3163.60,1118.40 3550.00,1118.40"/>
    </edge>
    <edge id="E1top4" from="E1" to="top4" priority="-1">
        <lane id="E1top4_0" index="0" speed="13.89" length="386.40" shape="3154.80,1133.60 3154.80,1520.00"/>
        <lane id="E1top4_1" index="1" speed="13.89" length="386.40" shape="3151.60,1133.60 3151.60,1520.00"/>
    </edge>
    <edge id="bottom0A0" from="bottom0" to="bottom0A0.320.00" priority="-1">
        <lane id="bottom0A0_0" index="0" speed="13.89" length="316.00" shape="404.80,0.00 404.80,316.00"/>
        <lane id="bottom0A0_1" index="1" speed="13.89" length="316.00" shape="401.60,0.00 401.60,316.00"/>
    </edge>
    <edge id="bottom0A0.320.00" from="bottom0A0.320.00" to="A0" priority="-1">
        <lane id="bottom0A0.320.00_0" index="0" speed="13.89" length="62.40" shape="408.00,324.00 408.00,386.40"/>
        <lane id="bottom0A0.320.00_1" index="1" speed="13.89" length="62.40" shape="404.80,324.00 404.80,386.40"/>
        <lane id="bottom0A0.320.00_2" index="2" speed="13.89" length="62.40" shape="401.60,324.00 401.60,386.40"/>
    </edge>
    <edge id="bottom1B0" from="bottom1" to="bottom1B0.320.00" priority="-1">
        <lane id="bottom1B0_0" index="0" speed="13.89" length="316.00" shape="1054.80,0.00 1054.80,316.00"/>
        <lane id="bottom1B0_1" index="1" speed="13.89" length="316.00" shape="1051.60,0.00 1051.60,316.00"/>
    </edge>
    <edge id="bottom1B0.320.00" from="bottom1B0.320.00" to="B0" priority="-1">
        <lane id="bottom1B0.320.00_0" index="0" speed="13.89" length="62.40" shape="1058.00,324.00 1058.00,386.40"/>
        <lane id="bottom1B0.320.00_1" index="1" speed="13.89" length="62.40" shape="1054.80,324.00 1054.80,386.40"/>
        <lane id="bottom1B0.320.00_2" index="2" speed="13.89" length="62.40" shape="1051.60,324.00 1051.60,386.40"/>
    </edge>
    <edge id="bottom2C0" from="bottom2" to="bottom2C0.320.00" priority="-1">
        <lane id="bottom2C0_0" index="0" speed="13.89" length="316.00" shape="1834.80,0.00 1834.80,316.00"/>
        <lane id="bottom2C0_1" index="1" speed="13.89" length="316.00" shape="1831.60,0.00 1831.60,316.00"/>
    </edge>
    <edge id="bottom2C0.320.00" from="bottom2C0.320.00" to="C0" priority="-1">
        <lane id="bottom2C0.320.00_0" index="0" speed="13.89" length="62.40" shape="1838.00,324.00 1838.00,386.40"/>
        <lane id="bottom2C0.320.00_1" index="1" speed="13.89" length="62.40" shape="1834.80,324.00 1834.80,386.40"/>
        <lane id="bottom2C0.320.00_2" index="2" speed="13.89" length="62.40" shape="1831.60,324.00 1831.60,386.40"/>
    </edge>
    <edge id="bottom3D0" from="bottom3" to="bottom3D0.320.00" priority="-1">
        <lane id="bottom3D0_0" index="0" speed="13.89" length="316.00" shape="2534.80,0.00 2534.80,316.00"/>
        <lane id="bottom3D0_1" index="1" speed="13.89" length="316.00" shape="2531.60,0.00 2531.60,316.00"/>
    </edge>
    <edge id="bottom3D0.320.00" from="bottom3D0.320.00" to="D0" priority="-1">
        <lane id="bottom3D0.320.00_0" index="0" speed="13.89" length="62.40" shape="2538.00,324.00 2538.00,386.40"/>
        <lane id="bottom3D0.320.00_1" index="1" speed="13.89" length="62.40" shape="2534.80,324.00 2534.80,386.40"/>
        <lane id="bottom3D0.320.00_2" index="2" speed="13.89" length="62.40" shape="2531.60,324.00 2531.60,386.40"/>
    </edge>
    <edge id="bottom4E0" from="bottom4" to="bottom4E0.320.00" priority="-1">
        <lane id="bottom4E0_0" index="0" speed="13.89" length="316.00" shape="3154.80,0.00 3154.80,316.00"/>
        <lane id="bottom4E0_1" index="1" speed="13.89" length="316.00" shape="3151.60,0.00 3151.60,316.00"/>
    </edge>
    <edge id="bottom4E0.320.00" from="bottom4E0.320.00" to="E0" priority="-1">
        <lane id="bottom4E0.320.00_0" index="0" speed="13.89" length="62.40" shape="3158.00,324.00 3158.00,386.40"/>
        <lane id="bottom4E0.320.00_1" index="1" speed="13.89" length="62.40" shape="3154.80,324.00 3154.80,386.40"/>
        <lane id="bottom4E0.320.00_2" index="2" speed="13.89" length="62.40" shape="3151.60,324.00 3151.60,386.40"/>
    </edge>
    <edge id="left0A0" from="left0" to="left0A0.320.00" priority="-1">
        <lane id="left0A0_0" index="0" speed="13.89" length="316.00" shape="0.00,395.20 316.00,395.20"/>
        <lane id="left0A0_1" index="1" speed="13.89" length="316.00" shape="0.00,398.40 316.00,398.40"/>
    </edge>
    <edge id="left0A0.320.00" from="left0A0.320.00" to="A0" priority="-1">
        <lane id="left0A0.320.00_0" index="0" speed="13.89" length="62.40" shape="324.00,392.00 386.40,392.00"/>
        <lane id="left0A0.320.00_1" index="1" speed="13.89" length="62.40" shape="324.00,395.20 386.40,395.20"/>
        <lane id="left0A0.320.00_2" index="2" speed="13.89" length="62.40" shape="324.00,398.40 386.40,398.40"/>
    </edge>
    <edge id="left1A1" from="left1" to="left1A1.320.00" priority="-1">
        <lane id="left1A1_0" index="0" speed="13.89" length="316.00" shape="0.00,1115.20 316.00,1115.20"/>
        <lane id="left1A1_1" index="1" speed="13.89" length="316.00" shape="0.00,1118.40 316.00,1118.40"/>
    </edge>
    <edge id="left1A1.320.00" from="left1A1.320.00" to="A1" priority="-1">
        <lane id="left1A1.320.00_0" index="0" speed="13.89" length="62.40" shape="324.00,1112.00 386.40,1112.00"/>
        <lane id="left1A1.320.00_1" index="1" speed="13.89" length="62.40" shape="324.00,1115.20 386.40,1115.20"/>
        <lane id="left1A1.320.00_2" index="2" speed="13.89" length="62.40" shape="324.00,1118.40 386.40,1118.40"/>
    </edge>
    <edge id="right0E0" from="right0" to="right0E0.320.00" priority="-1">
        <lane id="right0E0_0" index="0" speed="13.89" length="316.00" shape="3550.00,404.80 3234.00,404.80"/>
        <lane id="right0E0_1" index="1" speed="13.89" length="316.00" shape="3550.00,401.60 3234.00,401.60"/>
    </edge>
    <edge id="right0E0.320.00" from="right0E0.320.00" to="E0" priority="-1">
        <lane id="right0E0.320.00_0" index="0" speed="13.89" length="62.40" shape="3226.00,408.00 3163.60,408.00"/>
        <lane id="right0E0.320.00_1" index="1" speed="13.89" length="62.40" shape="3226.00,404.80 3163.60,404.80"/>
        <lane id="right0E0.320.00_2" index="2" speed="13.89" length="62.40" shape="3226.00,401.60 3163.60,401.60"/>
    </edge>
    <edge id="right1E1" from="right1" to="right1E1.320.00" priority="-1">
        <lane id="right1E1_0" index="0" speed="13.89" length="316.00" shape="3550.00,1124.80 3234.00,1124.80"/>
        <lane id="right1E1_1" index="1" speed="13.89" length="316.00" shape="3550.00,1121.60 3234.00,1121.60"/>
    </edge>
    <edge id="right1E1.320.00" from="right1E1.320.00" to="E1" priority="-1">
        <lane id="right1E1.320.00_0" index="0" speed="13.89" length="62.40" shape="3226.00,1128.00 3163.60,1128.00"/>
        <lane id="right1E1.320.00_1" index="1" speed="13.89" length="62.40" shape="3226.00,1124.80 3163.60,1124.80"/>
        <lane id="right1E1.320.00_2" index="2" speed="13.89" length="62.40" shape="3226.00,1121.60 3163.60,1121.60"/>
    </edge>
    <edge id="top0A1" from="top0" to="top0A1.320.00" priority="-1">
        <lane id="top0A1_0" index="0" speed="13.89" length="316.00" shape="395.20,1520.00 395.20,1204.00"/>
        <lane id="top0A1_1" index="1" speed="13.89" length="316.00" shape="398.40,1520.00 398.40,1204.00"/>
    </edge>
    <edge id="top0A1.320.00" from="top0A1.320.00" to="A1" priority="-1">
        <lane id="top0A1.320.00_0" index="0" speed="13.89" length="62.40" shape="392.00,1196.00 392.00,1133.60"/>
        <lane id="top0A1.320.00_1" index="1" speed="13.89" length="62.40" shape="395.20,1196.00 395.20,1133.60"/>
        <lane id="top0A1.320.00_2" index="2" speed="13.89" length="62.40" shape="398.40,1196.00 398.40,1133.60"/>
    </edge>
    <edge id="top1B1" from="top1" to="top1B1.320.00" priority="-1">
        <lane id="top1B1_0" index="0" speed="13.89" length="316.00" shape="1045.20,1520.00 1045.20,1204.00"/>
        <lane id="top1B1_1" index="1" speed="13.89" length="316.00" shape="1048.40,1520.00 1048.40,1204.00"/>
    </edge>
    <edge id="top1B1.320.00" from="top1B1.320.00" to="B1" priority="-1">
        <lane id="top1B1.320.00_0" index="0" speed="13.89" length="62.40" shape="1042.00,1196.00 1042.00,1133.60"/>
        <lane id="top1B1.320.00_1" index="1" speed="13.89" length="62.40" shape="1045.20,1196.00 1045.20,1133.60"/>
        <lane id="top1B1.320.00_2" index="2" speed="13.89" length="62.40" shape="1048.40,1196.00 1048.40,1133.60"/>
    </edge>
    <edge id="top2C1" from="top2" to="top2C1.320.00" priority="-1">
        <lane id="top2C1_0" index="0" speed="13.89" length="316.00" shape="1825.20,1520.00 1825.20,1204.00"/>
        <lane id="top2C1_1" index="1" speed="13.89" length="316.00" shape="1828.40,1520.00 1828.40,1204.00"/>
    </edge>
    <edge id="top2C1.320.00" from="top2C1.320.00" to="C1" priority="-1">
        <lane id="top2C1.320.00_0" index="0" speed="13.89" length="62.40" shape="1822.00,1196.00 1822.00,1133.60"/>
        <lane id="top2C1.320.00_1" index="1" speed="13.89" length="62.40" shape="1825.20,1196.00 1825.20,1133.60"/>
        <lane id="top2C1.320.00_2" index="2" speed="13.89" length="62.40" shape="1828.40,1196.00 1828.40,1133.60"/>
    </edge>
    <edge id="top3D1" from="top3" to="top3D1.320.00" priority="-1">
        <lane id="top3D1_0" index="0" speed="13.89" length="316.00" shape="2525.20,1520.00 2525.20,1204.00"/>
        <lane id="top3D1_1" index="1" speed="13.89" length="316.00" shape="2528.40,1520.00 2528.40,1204.00"/>
    </edge>
    <edge id="top3D1.320.00" from="top3D1.320.00" to="D1" priority="-1">
        <lane id="top3D1.320.00_0" index="0" speed="13.89" length="62.40" shape="2522.00,1196.00 2522.00,1133.60"/>
        <lane id="top3D1.320.00_1" index="1" speed="13.89" length="62.40" shape="2525.20,1196.00 2525.20,1133.60"/>
        <lane id="top3D1.320.00_2" index="2" speed="13.89" length="62.40" shape="2528.40,1196.00 2528.40,1133.60"/>
    </edge>
    <edge id="top4E1" from="top4" to="top4E1.320.00" priority="-1">
        <lane id="top4E1_0" index="0" speed="13.89" length="316.00" shape="3145.20,1520.00 3145.20,1204.00"/>
        <lane id="top4E1_1" index="1" speed="13.89" length="316.00" shape="3148.40,1520.00 3148.40,1204.00"/>
    </edge>
    <edge id="top4E1.320.00" from="top4E1.320.00" to="E1" priority="-1">
        <lane id="top4E1.320.00_0" index="0" speed="13.89" length="62.40" shape="3142.00,1196.00 3142.00,1133.60"/>
        <lane id="top4E1.320.00_1" index="1" speed="13.89" length="62.40" shape="3145.20,1196.00 3145.20,1133.60"/>
        <lane id="top4E1.320.00_2" index="2" speed="13.89" length="62.40" shape="3148.40,1196.00 3148.40,1133.60"/>
    </edge>

    <tlLogic id="A0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="A1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="B0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="B1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="C0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="C1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="D0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="D1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="E0" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>
    <tlLogic id="E1" type="static" programID="0" offset="0">
        <phase duration="33" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrr"/>
        <phase duration="33" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyygrrrryyyg"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrG"/>
        <phase duration="3"  state="rrrrrrryrrrrrrry"/>
    </tlLogic>

    <junction id="A0" type="traffic_light" x="400.00" y="400.00" incLanes="A1A0.620.00_0 A1A0.620.00_1 A1A0.620.00_2 B0A0.620.00_0 B0A0.620.00_1 B0A0.620.00_2 bottom0A0.320.00_0 bottom0A0.320.00_1 bottom0A0.320.00_2 left0A0.320.00_0 left0A0.320.00_1 left0A0.320.00_2" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_16_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_17_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_18_0 :A0_12_0 :A0_13_0 :A0_13_1 :A0_19_0" shape="390.40,413.60 406.40,413.60 407.20,411.38 408.20,410.60 409.60,410.04 411.40,409.71 413.60,409.60 413.60,393.60 411.38,392.80 410.60,391.80 410.04,390.40 409.71,388.60 409.60,386.40 393.60,386.40 392.80,388.62 391.80,389.40 390.40,389.96 388.60,390.29 386.40,390.40 386.40,406.40 388.62,407.20 389.40,408.20 389.96,409.60 390.29,411.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A0A1.620.00" type="priority" x="400.00" y="1040.00" incLanes="A0A1_0 A0A1_1" intLanes=":A0A1.620.00_0_0 :A0A1.620.00_0_1 :A0A1.620.00_0_2" shape="400.00,1044.00 409.60,1044.00 408.77,1040.97 407.23,1039.03 406.64,1037.79 406.40,1036.00 400.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A0B0.620.00" type="priority" x="970.00" y="400.00" incLanes="A0B0_0 A0B0_1" intLanes=":A0B0.620.00_0_0 :A0B0.620.00_0_1 :A0B0.620.00_0_2" shape="974.00,400.00 974.00,390.40 970.97,391.23 969.03,392.77 967.79,393.36 966.00,393.60 966.00,400.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1" type="traffic_light" x="400.00" y="1120.00" incLanes="top0A1.320.00_0 top0A1.320.00_1 top0A1.320.00_2 B1A1.620.00_0 B1A1.620.00_1 B1A1.620.00_2 A0A1.620.00_0 A0A1.620.00_1 A0A1.620.00_2 left1A1.320.00_0 left1A1.320.00_1 left1A1.320.00_2" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_16_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_17_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_18_0 :A1_12_0 :A1_13_0 :A1_13_1 :A1_19_0" shape="390.40,1133.60 406.40,1133.60 407.20,1131.38 408.20,1130.60 409.60,1130.04 411.40,1129.71 413.60,1129.60 413.60,1113.60 411.38,1112.80 410.60,1111.80 410.04,1110.40 409.71,1108.60 409.60,1106.40 393.60,1106.40 392.80,1108.62 391.80,1109.40 390.40,1109.96 388.60,1110.29 386.40,1110.40 386.40,1126.40 388.62,1127.20 389.40,1128.20 389.96,1129.60 390.29,1131.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="A1A0.620.00" type="priority" x="400.00" y="480.00" incLanes="A1A0_0 A1A0_1" intLanes=":A1A0.620.00_0_0 :A1A0.620.00_0_1 :A1A0.620.00_0_2" shape="393.60,484.00 400.00,484.00 400.00,476.00 390.40,476.00 391.23,479.03 392.77,480.97 393.36,482.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="A1B1.620.00" type="priority" x="970.00" y="1120.00" incLanes="A1B1_0 A1B1_1" intLanes=":A1B1.620.00_0_0 :A1B1.620.00_0_1 :A1B1.620.00_0_2" shape="974.00,1120.00 974.00,1110.40 970.97,1111.23 969.03,1112.77 967.79,1113.36 966.00,1113.60 966.00,1120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0" type="traffic_light" x="1050.00" y="400.00" incLanes="B1B0.620.00_0 B1B0.620.00_1 B1B0.620.00_2 C0B0.620.00_0 C0B0.620.00_1 C0B0.620.00_2 bottom1B0.320.00_0 bottom1B0.320.00_1 bottom1B0.320.00_2 A0B0.620.00_0 A0B0.620.00_1 A0B0.620.00_2" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_16_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_17_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_18_0 :B0_12_0 :B0_13_0 :B0_13_1 :B0_19_0" shape="1040.40,413.60 1056.40,413.60 1057.20,411.38 1058.20,410.60 1059.60,410.04 1061.40,409.71 1063.60,409.60 1063.60,393.60 1061.38,392.80 1060.60,391.80 1060.04,390.40 1059.71,388.60 1059.60,386.40 1043.60,386.40 1042.80,388.62 1041.80,389.40 1040.40,389.96 1038.60,390.29 1036.40,390.40 1036.40,406.40 1038.62,407.20 1039.40,408.20 1039.96,409.60 1040.29,411.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B0A0.620.00" type="priority" x="480.00" y="400.00" incLanes="B0A0_0 B0A0_1" intLanes=":B0A0.620.00_0_0 :B0A0.620.00_0_1 :B0A0.620.00_0_2" shape="484.00,406.40 484.00,400.00 476.00,400.00 476.00,409.60 479.03,408.77 480.97,407.23 482.21,406.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0B1.620.00" type="priority" x="1050.00" y="1040.00" incLanes="B0B1_0 B0B1_1" intLanes=":B0B1.620.00_0_0 :B0B1.620.00_0_1 :B0B1.620.00_0_2" shape="1050.00,1044.00 1059.60,1044.00 1058.77,1040.97 1057.23,1039.03 1056.64,1037.79 1056.40,1036.00 1050.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B0C0.620.00" type="priority" x="1750.00" y="400.00" incLanes="B0C0_0 B0C0_1" intLanes=":B0C0.620.00_0_0 :B0C0.620.00_0_1 :B0C0.620.00_0_2" shape="1754.00,400.00 1754.00,390.40 1750.97,391.23 1749.03,392.77 1747.79,393.36 1746.00,393.60 1746.00,400.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1" type="traffic_light" x="1050.00" y="1120.00" incLanes="top1B1.320.00_0 top1B1.320.00_1 top1B1.320.00_2 C1B1.620.00_0 C1B1.620.00_1 C1B1.620.00_2 B0B1.620.00_0 B0B1.620.00_1 B0B1.620.00_2 A1B1.620.00_0 A1B1.620.00_1 A1B1.620.00_2" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_17_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_18_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_19_0" shape="1040.40,1133.60 1056.40,1133.60 1057.20,1131.38 1058.20,1130.60 1059.60,1130.04 1061.40,1129.71 1063.60,1129.60 1063.60,1113.60 1061.38,1112.80 1060.60,1111.80 1060.04,1110.40 1059.71,1108.60 1059.60,1106.40 1043.60,1106.40 1042.80,1108.62 1041.80,1109.40 1040.40,1109.96 1038.60,1110.29 1036.40,1110.40 1036.40,1126.40 1038.62,1127.20 1039.40,1128.20 1039.96,1129.60 1040.29,1131.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="B1A1.620.00" type="priority" x="480.00" y="1120.00" incLanes="B1A1_0 B1A1_1" intLanes=":B1A1.620.00_0_0 :B1A1.620.00_0_1 :B1A1.620.00_0_2" shape="484.00,1126.40 484.00,1120.00 476.00,1120.00 476.00,1129.60 479.03,1128.77 480.97,1127.23 482.21,1126.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1B0.620.00" type="priority" x="1050.00" y="480.00" incLanes="B1B0_0 B1B0_1" intLanes=":B1B0.620.00_0_0 :B1B0.620.00_0_1 :B1B0.620.00_0_2" shape="1043.60,484.00 1050.00,484.00 1050.00,476.00 1040.40,476.00 1041.23,479.03 1042.77,480.97 1043.36,482.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="B1C1.620.00" type="priority" x="1750.00" y="1120.00" incLanes="B1C1_0 B1C1_1" intLanes=":B1C1.620.00_0_0 :B1C1.620.00_0_1 :B1C1.620.00_0_2" shape="1754.00,1120.00 1754.00,1110.40 1750.97,1111.23 1749.03,1112.77 1747.79,1113.36 1746.00,1113.60 1746.00,1120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0" type="traffic_light" x="1830.00" y="400.00" incLanes="C1C0.620.00_0 C1C0.620.00_1 C1C0.620.00_2 D0C0.620.00_0 D0C0.620.00_1 D0C0.620.00_2 bottom2C0.320.00_0 bottom2C0.320.00_1 bottom2C0.320.00_2 B0C0.620.00_0 B0C0.620.00_1 B0C0.620.00_2" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_16_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_17_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_18_0 :C0_12_0 :C0_13_0 :C0_13_1 :C0_19_0" shape="1820.40,413.60 1836.40,413.60 1837.20,411.38 1838.20,410.60 1839.60,410.04 1841.40,409.71 1843.60,409.60 1843.60,393.60 1841.38,392.80 1840.60,391.80 1840.04,390.40 1839.71,388.60 1839.60,386.40 1823.60,386.40 1822.80,388.62 1821.80,389.40 1820.40,389.96 1818.60,390.29 1816.40,390.40 1816.40,406.40 1818.62,407.20 1819.40,408.20 1819.96,409.60 1820.29,411.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C0B0.620.00" type="priority" x="1130.00" y="400.00" incLanes="C0B0_0 C0B0_1" intLanes=":C0B0.620.00_0_0 :C0B0.620.00_0_1 :C0B0.620.00_0_2" shape="1134.00,406.40 1134.00,400.00 1126.00,400.00 1126.00,409.60 1129.03,408.77 1130.97,407.23 1132.21,406.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0C1.620.00" type="priority" x="1830.00" y="1040.00" incLanes="C0C1_0 C0C1_1" intLanes=":C0C1.620.00_0_0 :C0C1.620.00_0_1 :C0C1.620.00_0_2" shape="1830.00,1044.00 1839.60,1044.00 1838.77,1040.97 1837.23,1039.03 1836.64,1037.79 1836.40,1036.00 1830.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C0D0.620.00" type="priority" x="2450.00" y="400.00" incLanes="C0D0_0 C0D0_1" intLanes=":C0D0.620.00_0_0 :C0D0.620.00_0_1 :C0D0.620.00_0_2" shape="2454.00,400.00 2454.00,390.40 2450.97,391.23 2449.03,392.77 2447.79,393.36 2446.00,393.60 2446.00,400.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1" type="traffic_light" x="1830.00" y="1120.00" incLanes="top2C1.320.00_0 top2C1.320.00_1 top2C1.320.00_2 D1C1.620.00_0 D1C1.620.00_1 D1C1.620.00_2 C0C1.620.00_0 C0C1.620.00_1 C0C1.620.00_2 B1C1.620.00_0 B1C1.620.00_1 B1C1.620.00_2" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_16_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_17_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_18_0 :C1_12_0 :C1_13_0 :C1_13_1 :C1_19_0" shape="1820.40,1133.60 1836.40,1133.60 1837.20,1131.38 1838.20,1130.60 1839.60,1130.04 1841.40,1129.71 1843.60,1129.60 1843.60,1113.60 1841.38,1112.80 1840.60,1111.80 1840.04,1110.40 1839.71,1108.60 1839.60,1106.40 1823.60,1106.40 1822.80,1108.62 1821.80,1109.40 1820.40,1109.96 1818.60,1110.29 1816.40,1110.40 1816.40,1126.40 1818.62,1127.20 1819.40,1128.20 1819.96,1129.60 1820.29,1131.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="C1B1.620.00" type="priority" x="1130.00" y="1120.00" incLanes="C1B1_0 C1B1_1" intLanes=":C1B1.620.00_0_0 :C1B1.620.00_0_1 :C1B1.620.00_0_2" shape="1134.00,1126.40 1134.00,1120.00 1126.00,1120.00 1126.00,1129.60 1129.03,1128.77 1130.97,1127.23 1132.21,1126.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1C0.620.00" type="priority" x="1830.00" y="480.00" incLanes="C1C0_0 C1C0_1" intLanes=":C1C0.620.00_0_0 :C1C0.620.00_0_1 :C1C0.620.00_0_2" shape="1823.60,484.00 1830.00,484.00 1830.00,476.00 1820.40,476.00 1821.23,479.03 1822.77,480.97 1823.36,482.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="C1D1.620.00" type="priority" x="2450.00" y="1120.00" incLanes="C1D1_0 C1D1_1" intLanes=":C1D1.620.00_0_0 :C1D1.620.00_0_1 :C1D1.620.00_0_2" shape="2454.00,1120.00 2454.00,1110.40 2450.97,1111.23 2449.03,1112.77 2447.79,1113.36 2446.00,1113.60 2446.00,1120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0" type="traffic_light" x="2530.00" y="400.00" incLanes="D1D0.620.00_0 D1D0.620.00_1 D1D0.620.00_2 E0D0.620.00_0 E0D0.620.00_1 E0D0.620.00_2 bottom3D0.320.00_0 bottom3D0.320.00_1 bottom3D0.320.00_2 C0D0.620.00_0 C0D0.620.00_1 C0D0.620.00_2" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_16_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_17_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_18_0 :D0_12_0 :D0_13_0 :D0_13_1 :D0_19_0" shape="2520.40,413.60 2536.40,413.60 2537.20,411.38 2538.20,410.60 2539.60,410.04 2541.40,409.71 2543.60,409.60 2543.60,393.60 2541.38,392.80 2540.60,391.80 2540.04,390.40 2539.71,388.60 2539.60,386.40 2523.60,386.40 2522.80,388.62 2521.80,389.40 2520.40,389.96 2518.60,390.29 2516.40,390.40 2516.40,406.40 2518.62,407.20 2519.40,408.20 2519.96,409.60 2520.29,411.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D0C0.620.00" type="priority" x="1910.00" y="400.00" incLanes="D0C0_0 D0C0_1" intLanes=":D0C0.620.00_0_0 :D0C0.620.00_0_1 :D0C0.620.00_0_2" shape="1914.00,406.40 1914.00,400.00 1906.00,400.00 1906.00,409.60 1909.03,408.77 1910.97,407.23 1912.21,406.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0D1.620.00" type="priority" x="2530.00" y="1040.00" incLanes="D0D1_0 D0D1_1" intLanes=":D0D1.620.00_0_0 :D0D1.620.00_0_1 :D0D1.620.00_0_2" shape="2530.00,1044.00 2539.60,1044.00 2538.77,1040.97 2537.23,1039.03 2536.64,1037.79 2536.40,1036.00 2530.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D0E0.620.00" type="priority" x="3070.00" y="400.00" incLanes="D0E0_0 D0E0_1" intLanes=":D0E0.620.00_0_0 :D0E0.620.00_0_1 :D0E0.620.00_0_2" shape="3074.00,400.00 3074.00,390.40 3070.97,391.23 3069.03,392.77 3067.79,393.36 3066.00,393.60 3066.00,400.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1" type="traffic_light" x="2530.00" y="1120.00" incLanes="top3D1.320.00_0 top3D1.320.00_1 top3D1.320.00_2 E1D1.620.00_0 E1D1.620.00_1 E1D1.620.00_2 D0D1.620.00_0 D0D1.620.00_1 D0D1.620.00_2 C1D1.620.00_0 C1D1.620.00_1 C1D1.620.00_2" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_16_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_17_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_18_0 :D1_12_0 :D1_13_0 :D1_13_1 :D1_19_0" shape="2520.40,1133.60 2536.40,1133.60 2537.20,1131.38 2538.20,1130.60 2539.60,1130.04 2541.40,1129.71 2543.60,1129.60 2543.60,1113.60 2541.38,1112.80 2540.60,1111.80 2540.04,1110.40 2539.71,1108.60 2539.60,1106.40 2523.60,1106.40 2522.80,1108.62 2521.80,1109.40 2520.40,1109.96 2518.60,1110.29 2516.40,1110.40 2516.40,1126.40 2518.62,1127.20 2519.40,1128.20 2519.96,1129.60 2520.29,1131.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="D1C1.620.00" type="priority" x="1910.00" y="1120.00" incLanes="D1C1_0 D1C1_1" intLanes=":D1C1.620.00_0_0 :D1C1.620.00_0_1 :D1C1.620.00_0_2" shape="1914.00,1126.40 1914.00,1120.00 1906.00,1120.00 1906.00,1129.60 1909.03,1128.77 1910.97,1127.23 1912.21,1126.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1D0.620.00" type="priority" x="2530.00" y="480.00" incLanes="D1D0_0 D1D0_1" intLanes=":D1D0.620.00_0_0 :D1D0.620.00_0_1 :D1D0.620.00_0_2" shape="2523.60,484.00 2530.00,484.00 2530.00,476.00 2520.40,476.00 2521.23,479.03 2522.77,480.97 2523.36,482.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="D1E1.620.00" type="priority" x="3070.00" y="1120.00" incLanes="D1E1_0 D1E1_1" intLanes=":D1E1.620.00_0_0 :D1E1.620.00_0_1 :D1E1.620.00_0_2" shape="3074.00,1120.00 3074.00,1110.40 3070.97,1111.23 3069.03,1112.77 3067.79,1113.36 3066.00,1113.60 3066.00,1120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E0" type="traffic_light" x="3150.00" y="400.00" incLanes="E1E0.620.00_0 E1E0.620.00_1 E1E0.620.00_2 right0E0.320.00_0 right0E0.320.00_1 right0E0.320.00_2 bottom4E0.320.00_0 bottom4E0.320.00_1 bottom4E0.320.00_2 D0E0.620.00_0 D0E0.620.00_1 D0E0.620.00_2" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_16_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_17_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_18_0 :E0_12_0 :E0_13_0 :E0_13_1 :E0_19_0" shape="3140.40,413.60 3156.40,413.60 3157.20,411.38 3158.20,410.60 3159.60,410.04 3161.40,409.71 3163.60,409.60 3163.60,393.60 3161.38,392.80 3160.60,391.80 3160.04,390.40 3159.71,388.60 3159.60,386.40 3143.60,386.40 3142.80,388.62 3141.80,389.40 3140.40,389.96 3138.60,390.29 3136.40,390.40 3136.40,406.40 3138.62,407.20 3139.40,408.20 3139.96,409.60 3140.29,411.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E0D0.620.00" type="priority" x="2610.00" y="400.00" incLanes="E0D0_0 E0D0_1" intLanes=":E0D0.620.00_0_0 :E0D0.620.00_0_1 :E0D0.620.00_0_2" shape="2614.00,406.40 2614.00,400.00 2606.00,400.00 2606.00,409.60 2609.03,408.77 2610.97,407.23 2612.21,406.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E0E1.620.00" type="priority" x="3150.00" y="1040.00" incLanes="E0E1_0 E0E1_1" intLanes=":E0E1.620.00_0_0 :E0E1.620.00_0_1 :E0E1.620.00_0_2" shape="3150.00,1044.00 3159.60,1044.00 3158.77,1040.97 3157.23,1039.03 3156.64,1037.79 3156.40,1036.00 3150.00,1036.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1" type="traffic_light" x="3150.00" y="1120.00" incLanes="top4E1.320.00_0 top4E1.320.00_1 top4E1.320.00_2 right1E1.320.00_0 right1E1.320.00_1 right1E1.320.00_2 E0E1.620.00_0 E0E1.620.00_1 E0E1.620.00_2 D1E1.620.00_0 D1E1.620.00_1 D1E1.620.00_2" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_16_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_17_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_18_0 :E1_12_0 :E1_13_0 :E1_13_1 :E1_19_0" shape="3140.40,1133.60 3156.40,1133.60 3157.20,1131.38 3158.20,1130.60 3159.60,1130.04 3161.40,1129.71 3163.60,1129.60 3163.60,1113.60 3161.38,1112.80 3160.60,1111.80 3160.04,1110.40 3159.71,1108.60 3159.60,1106.40 3143.60,1106.40 3142.80,1108.62 3141.80,1109.40 3140.40,1109.96 3138.60,1110.29 3136.40,1110.40 3136.40,1126.40 3138.62,1127.20 3139.40,1128.20 3139.96,1129.60 3140.29,1131.40">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="E1D1.620.00" type="priority" x="2610.00" y="1120.00" incLanes="E1D1_0 E1D1_1" intLanes=":E1D1.620.00_0_0 :E1D1.620.00_0_1 :E1D1.620.00_0_2" shape="2614.00,1126.40 2614.00,1120.00 2606.00,1120.00 2606.00,1129.60 2609.03,1128.77 2610.97,1127.23 2612.21,1126.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="E1E0.620.00" type="priority" x="3150.00" y="480.00" incLanes="E1E0_0 E1E0_1" intLanes=":E1E0.620.00_0_0 :E1E0.620.00_0_1 :E1E0.620.00_0_2" shape="3143.60,484.00 3150.00,484.00 3150.00,476.00 3140.40,476.00 3141.23,479.03 3142.77,480.97 3143.36,482.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom0" type="dead_end" x="400.00" y="0.00" incLanes="A0bottom0_0 A0bottom0_1" intLanes="" shape="400.00,0.00 393.60,0.00 400.00,0.00" fringe="outer"/>
    <junction id="bottom0A0.320.00" type="priority" x="400.00" y="320.00" incLanes="bottom0A0_0 bottom0A0_1" intLanes=":bottom0A0.320.00_0_0 :bottom0A0.320.00_0_1 :bottom0A0.320.00_0_2" shape="400.00,324.00 409.60,324.00 408.77,320.97 407.23,319.03 406.64,317.79 406.40,316.00 400.00,316.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom1" type="dead_end" x="1050.00" y="0.00" incLanes="B0bottom1_0 B0bottom1_1" intLanes="" shape="1050.00,0.00 1043.60,0.00 1050.00,0.00" fringe="outer"/>
    <junction id="bottom1B0.320.00" type="priority" x="1050.00" y="320.00" incLanes="bottom1B0_0 bottom1B0_1" intLanes=":bottom1B0.320.00_0_0 :bottom1B0.320.00_0_1 :bottom1B0.320.00_0_2" shape="1050.00,324.00 1059.60,324.00 1058.77,320.97 1057.23,319.03 1056.64,317.79 1056.40,316.00 1050.00,316.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom2" type="dead_end" x="1830.00" y="0.00" incLanes="C0bottom2_0 C0bottom2_1" intLanes="" shape="1830.00,0.00 1823.60,0.00 1830.00,0.00" fringe="outer"/>
    <junction id="bottom2C0.320.00" type="priority" x="1830.00" y="320.00" incLanes="bottom2C0_0 bottom2C0_1" intLanes=":bottom2C0.320.00_0_0 :bottom2C0.320.00_0_1 :bottom2C0.320.00_0_2" shape="1830.00,324.00 1839.60,324.00 1838.77,320.97 1837.23,319.03 1836.64,317.79 1836.40,316.00 1830.00,316.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom3" type="dead_end" x="2530.00" y="0.00" incLanes="D0bottom3_0 D0bottom3_1" intLanes="" shape="2530.00,0.00 2523.60,0.00 2530.00,0.00" fringe="outer"/>
    <junction id="bottom3D0.320.00" type="priority" x="2530.00" y="320.00" incLanes="bottom3D0_0 bottom3D0_1" intLanes=":bottom3D0.320.00_0_0 :bottom3D0.320.00_0_1 :bottom3D0.320.00_0_2" shape="2530.00,324.00 2539.60,324.00 2538.77,320.97 2537.23,319.03 2536.64,317.79 2536.40,316.00 2530.00,316.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="bottom4" type="dead_end" x="3150.00" y="0.00" incLanes="E0bottom4_0 E0bottom4_1" intLanes="" shape="3150.00,0.00 3143.60,0.00 3150.00,0.00" fringe="outer"/>
    <junction id="bottom4E0.320.00" type="priority" x="3150.00" y="320.00" incLanes="bottom4E0_0 bottom4E0_1" intLanes=":bottom4E0.320.00_0_0 :bottom4E0.320.00_0_1 :bottom4E0.320.00_0_2" shape="3150.00,324.00 3159.60,324.00 3158.77,320.97 3157.23,319.03 3156.64,317.79 3156.40,316.00 3150.00,316.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left0" type="dead_end" x="0.00" y="400.00" incLanes="A0left0_0 A0left0_1" intLanes="" shape="0.00,400.00 0.00,406.40 0.00,400.00" fringe="outer"/>
    <junction id="left0A0.320.00" type="priority" x="320.00" y="400.00" incLanes="left0A0_0 left0A0_1" intLanes=":left0A0.320.00_0_0 :left0A0.320.00_0_1 :left0A0.320.00_0_2" shape="324.00,400.00 324.00,390.40 320.97,391.23 319.03,392.77 317.79,393.36 316.00,393.60 316.00,400.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="left1" type="dead_end" x="0.00" y="1120.00" incLanes="A1left1_0 A1left1_1" intLanes="" shape="0.00,1120.00 0.00,1126.40 0.00,1120.00" fringe="outer"/>
    <junction id="left1A1.320.00" type="priority" x="320.00" y="1120.00" incLanes="left1A1_0 left1A1_1" intLanes=":left1A1.320.00_0_0 :left1A1.320.00_0_1 :left1A1.320.00_0_2" shape="324.00,1120.00 324.00,1110.40 320.97,1111.23 319.03,1112.77 317.79,1113.36 316.00,1113.60 316.00,1120.00">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right0" type="dead_end" x="3550.00" y="400.00" incLanes="E0right0_0 E0right0_1" intLanes="" shape="3550.00,400.00 3550.00,393.60 3550.00,400.00" fringe="outer"/>
    <junction id="right0E0.320.00" type="priority" x="3230.00" y="400.00" incLanes="right0E0_0 right0E0_1" intLanes=":right0E0.320.00_0_0 :right0E0.320.00_0_1 :right0E0.320.00_0_2" shape="3234.00,406.40 3234.00,400.00 3226.00,400.00 3226.00,409.60 3229.03,408.77 3230.97,407.23 3232.21,406.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="right1" type="dead_end" x="3550.00" y="1120.00" incLanes="E1right1_0 E1right1_1" intLanes="" shape="3550.00,1120.00 3550.00,1113.60 3550.00,1120.00" fringe="outer"/>
    <junction id="right1E1.320.00" type="priority" x="3230.00" y="1120.00" incLanes="right1E1_0 right1E1_1" intLanes=":right1E1.320.00_0_0 :right1E1.320.00_0_1 :right1E1.320.00_0_2" shape="3234.00,1126.40 3234.00,1120.00 3226.00,1120.00 3226.00,1129.60 3229.03,1128.77 3230.97,1127.23 3232.21,1126.64">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top0" type="dead_end" x="400.00" y="1520.00" incLanes="A1top0_0 A1top0_1" intLanes="" shape="400.00,1520.00 406.40,1520.00 400.00,1520.00" fringe="outer"/>
    <junction id="top0A1.320.00" type="priority" x="400.00" y="1200.00" incLanes="top0A1_0 top0A1_1" intLanes=":top0A1.320.00_0_0 :top0A1.320.00_0_1 :top0A1.320.00_0_2" shape="393.60,1204.00 400.00,1204.00 400.00,1196.00 390.40,1196.00 391.23,1199.03 392.77,1200.97 393.36,1202.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top1" type="dead_end" x="1050.00" y="1520.00" incLanes="B1top1_0 B1top1_1" intLanes="" shape="1050.00,1520.00 1056.40,1520.00 1050.00,1520.00" fringe="outer"/>
    <junction id="top1B1.320.00" type="priority" x="1050.00" y="1200.00" incLanes="top1B1_0 top1B1_1" intLanes=":top1B1.320.00_0_0 :top1B1.320.00_0_1 :top1B1.320.00_0_2" shape="1043.60,1204.00 1050.00,1204.00 1050.00,1196.00 1040.40,1196.00 1041.23,1199.03 1042.77,1200.97 1043.36,1202.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top2" type="dead_end" x="1830.00" y="1520.00" incLanes="C1top2_0 C1top2_1" intLanes="" shape="1830.00,1520.00 1836.40,1520.00 1830.00,1520.00" fringe="outer"/>
    <junction id="top2C1.320.00" type="priority" x="1830.00" y="1200.00" incLanes="top2C1_0 top2C1_1" intLanes=":top2C1.320.00_0_0 :top2C1.320.00_0_1 :top2C1.320.00_0_2" shape="1823.60,1204.00 1830.00,1204.00 1830.00,1196.00 1820.40,1196.00 1821.23,1199.03 1822.77,1200.97 1823.36,1202.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top3" type="dead_end" x="2530.00" y="1520.00" incLanes="D1top3_0 D1top3_1" intLanes="" shape="2530.00,1520.00 2536.40,1520.00 2530.00,1520.00" fringe="outer"/>
    <junction id="top3D1.320.00" type="priority" x="2530.00" y="1200.00" incLanes="top3D1_0 top3D1_1" intLanes=":top3D1.320.00_0_0 :top3D1.320.00_0_1 :top3D1.320.00_0_2" shape="2523.60,1204.00 2530.00,1204.00 2530.00,1196.00 2520.40,1196.00 2521.23,1199.03 2522.77,1200.97 2523.36,1202.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="top4" type="dead_end" x="3150.00" y="1520.00" incLanes="E1top4_0 E1top4_1" intLanes="" shape="3150.00,1520.00 3156.40,1520.00 3150.00,1520.00" fringe="outer"/>
    <junction id="top4E1.320.00" type="priority" x="3150.00" y="1200.00" incLanes="top4E1_0 top4E1_1" intLanes=":top4E1.320.00_0_0 :top4E1.320.00_0_1 :top4E1.320.00_0_2" shape="3143.60,1204.00 3150.00,1204.00 3150.00,1196.00 3140.40,1196.00 3141.23,1199.03 3142.77,1200.97 3143.36,1202.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>

    <junction id=":A0_16_0" type="internal" x="399.58" y="406.57" incLanes=":A0_3_0 bottom0A0.320.00_0 bottom0A0.320.00_1" intLanes=":A0_5_0 :A0_5_1 :A0_7_0 :A0_8_0 :A0_9_0 :A0_9_1 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_17_0" type="internal" x="406.57" y="400.42" incLanes=":A0_7_0 left0A0.320.00_0 left0A0.320.00_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_9_0 :A0_9_1 :A0_11_0 :A0_12_0 :A0_13_0 :A0_13_1"/>
    <junction id=":A0_18_0" type="internal" x="400.42" y="393.43" incLanes=":A0_11_0 A1A0.620.00_0 A1A0.620.00_1" intLanes=":A0_0_0 :A0_1_0 :A0_1_1 :A0_5_0 :A0_5_1 :A0_7_0 :A0_13_0 :A0_13_1 :A0_15_0"/>
    <junction id=":A0_19_0" type="internal" x="393.43" y="399.58" incLanes=":A0_15_0 B0A0.620.00_0 B0A0.620.00_1" intLanes=":A0_1_0 :A0_1_1 :A0_3_0 :A0_4_0 :A0_5_0 :A0_5_1 :A0_9_0 :A0_9_1 :A0_11_0"/>
    <junction id=":A1_16_0" type="internal" x="399.58" y="1126.57" incLanes=":A1_3_0 A0A1.620.00_0 A0A1.620.00_1" intLanes=":A1_5_0 :A1_5_1 :A1_7_0 :A1_8_0 :A1_9_0 :A1_9_1 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_17_0" type="internal" x="406.57" y="1120.42" incLanes=":A1_7_0 left1A1.320.00_0 left1A1.320.00_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_9_0 :A1_9_1 :A1_11_0 :A1_12_0 :A1_13_0 :A1_13_1"/>
    <junction id=":A1_18_0" type="internal" x="400.42" y="1113.43" incLanes=":A1_11_0 top0A1.320.00_0 top0A1.320.00_1" intLanes=":A1_0_0 :A1_1_0 :A1_1_1 :A1_5_0 :A1_5_1 :A1_7_0 :A1_13_0 :A1_13_1 :A1_15_0"/>
    <junction id=":A1_19_0" type="internal" x="393.43" y="1119.58" incLanes=":A1_15_0 B1A1.620.00_0 B1A1.620.00_1" intLanes=":A1_1_0 :A1_1_1 :A1_3_0 :A1_4_0 :A1_5_0 :A1_5_1 :A1_9_0 :A1_9_1 :A1_11_0"/>
    <junction id=":B0_16_0" type="internal" x="1049.58" y="406.57" incLanes=":B0_3_0 bottom1B0.320.00_0 bottom1B0.320.00_1" intLanes=":B0_5_0 :B0_5_1 :B0_7_0 :B0_8_0 :B0_9_0 :B0_9_1 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_17_0" type="internal" x="1056.57" y="400.42" incLanes=":B0_7_0 A0B0.620.00_0 A0B0.620.00_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_9_0 :B0_9_1 :B0_11_0 :B0_12_0 :B0_13_0 :B0_13_1"/>
    <junction id=":B0_18_0" type="internal" x="1050.42" y="393.43" incLanes=":B0_11_0 B1B0.620.00_0 B1B0.620.00_1" intLanes=":B0_0_0 :B0_1_0 :B0_1_1 :B0_5_0 :B0_5_1 :B0_7_0 :B0_13_0 :B0_13_1 :B0_15_0"/>
    <junction id=":B0_19_0" type="internal" x="1043.43" y="399.58" incLanes=":B0_15_0 C0B0.620.00_0 C0B0.620.00_1" intLanes=":B0_1_0 :B0_1_1 :B0_3_0 :B0_4_0 :B0_5_0 :B0_5_1 :B0_9_0 :B0_9_1 :B0_11_0"/>
    <junction id=":B1_16_0" type="internal" x="1049.58" y="1126.57" incLanes=":B1_3_0 B0B1.620.00_0 B0B1.620.00_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="1056.57" y="1120.42" incLanes=":B1_7_0 A1B1.620.00_0 A1B1.620.00_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_9_0 :B1_9_1 :B1_11_0 :B1_12_0 :B1_13_0 :B1_13_1"/>
    <junction id=":B1_18_0" type="internal" x="1050.42" y="1113.43" incLanes=":B1_11_0 top1B1.320.00_0 top1B1.320.00_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_19_0" type="internal" x="1043.43" y="1119.58" incLanes=":B1_15_0 C1B1.620.00_0 C1B1.620.00_1" intLanes=":B1_1_0 :B1_1_1 :B1_3_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_9_0 :B1_9_1 :B1_11_0"/>
    <junction id=":C0_16_0" type="internal" x="1829.58" y="406.57" incLanes=":C0_3_0 bottom2C0.320.00_0 bottom2C0.320.00_1" intLanes=":C0_5_0 :C0_5_1 :C0_7_0 :C0_8_0 :C0_9_0 :C0_9_1 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_17_0" type="internal" x="1836.57" y="400.42" incLanes=":C0_7_0 B0C0.620.00_0 B0C0.620.00_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_9_0 :C0_9_1 :C0_11_0 :C0_12_0 :C0_13_0 :C0_13_1"/>
    <junction id=":C0_18_0" type="internal" x="1830.42" y="393.43" incLanes=":C0_11_0 C1C0.620.00_0 C1C0.620.00_1" intLanes=":C0_0_0 :C0_1_0 :C0_1_1 :C0_5_0 :C0_5_1 :C0_7_0 :C0_13_0 :C0_13_1 :C0_15_0"/>
    <junction id=":C0_19_0" type="internal" x="1823.43" y="399.58" incLanes=":C0_15_0 D0C0.620.00_0 D0C0.620.00_1" intLanes=":C0_1_0 :C0_1_1 :C0_3_0 :C0_4_0 :C0_5_0 :C0_5_1 :C0_9_0 :C0_9_1 :C0_11_0"/>
    <junction id=":C1_16_0" type="internal" x="1829.58" y="1126.57" incLanes=":C1_3_0 C0C1.620.00_0 C0C1.620.00_1" intLanes=":C1_5_0 :C1_5_1 :C1_7_0 :C1_8_0 :C1_9_0 :C1_9_1 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_17_0" type="internal" x="1836.57" y="1120.42" incLanes=":C1_7_0 B1C1.620.00_0 B1C1.620.00_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_9_0 :C1_9_1 :C1_11_0 :C1_12_0 :C1_13_0 :C1_13_1"/>
    <junction id=":C1_18_0" type="internal" x="1830.42" y="1113.43" incLanes=":C1_11_0 top2C1.320.00_0 top2C1.320.00_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_5_0 :C1_5_1 :C1_7_0 :C1_13_0 :C1_13_1 :C1_15_0"/>
    <junction id=":C1_19_0" type="internal" x="1823.43" y="1119.58" incLanes=":C1_15_0 D1C1.620.00_0 D1C1.620.00_1" intLanes=":C1_1_0 :C1_1_1 :C1_3_0 :C1_4_0 :C1_5_0 :C1_5_1 :C1_9_0 :C1_9_1 :C1_11_0"/>
    <junction id=":D0_16_0" type="internal" x="2529.58" y="406.57" incLanes=":D0_3_0 bottom3D0.320.00_0 bottom3D0.320.00_1" intLanes=":D0_5_0 :D0_5_1 :D0_7_0 :D0_8_0 :D0_9_0 :D0_9_1 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_17_0" type="internal" x="2536.57" y="400.42" incLanes=":D0_7_0 C0D0.620.00_0 C0D0.620.00_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_9_0 :D0_9_1 :D0_11_0 :D0_12_0 :D0_13_0 :D0_13_1"/>
    <junction id=":D0_18_0" type="internal" x="2530.42" y="393.43" incLanes=":D0_11_0 D1D0.620.00_0 D1D0.620.00_1" intLanes=":D0_0_0 :D0_1_0 :D0_1_1 :D0_5_0 :D0_5_1 :D0_7_0 :D0_13_0 :D0_13_1 :D0_15_0"/>
    <junction id=":D0_19_0" type="internal" x="2523.43" y="399.58" incLanes=":D0_15_0 E0D0.620.00_0 E0D0.620.00_1" intLanes=":D0_1_0 :D0_1_1 :D0_3_0 :D0_4_0 :D0_5_0 :D0_5_1 :D0_9_0 :D0_9_1 :D0_11_0"/>
    <junction id=":D1_16_0" type="internal" x="2529.58" y="1126.57" incLanes=":D1_3_0 D0D1.620.00_0 D0D1.620.00_1" intLanes=":D1_5_0 :D1_5_1 :D1_7_0 :D1_8_0 :D1_9_0 :D1_9_1 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_17_0" type="internal" x="2536.57" y="1120.42" incLanes=":D1_7_0 C1D1.620.00_0 C1D1.620.00_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_9_0 :D1_9_1 :D1_11_0 :D1_12_0 :D1_13_0 :D1_13_1"/>
    <junction id=":D1_18_0" type="internal" x="2530.42" y="1113.43" incLanes=":D1_11_0 top3D1.320.00_0 top3D1.320.00_1" intLanes=":D1_0_0 :D1_1_0 :D1_1_1 :D1_5_0 :D1_5_1 :D1_7_0 :D1_13_0 :D1_13_1 :D1_15_0"/>
    <junction id=":D1_19_0" type="internal" x="2523.43" y="1119.58" incLanes=":D1_15_0 E1D1.620.00_0 E1D1.620.00_1" intLanes=":D1_1_0 :D1_1_1 :D1_3_0 :D1_4_0 :D1_5_0 :D1_5_1 :D1_9_0 :D1_9_1 :D1_11_0"/>
    <junction id=":E0_16_0" type="internal" x="3149.58" y="406.57" incLanes=":E0_3_0 bottom4E0.320.00_0 bottom4E0.320.00_1" intLanes=":E0_5_0 :E0_5_1 :E0_7_0 :E0_8_0 :E0_9_0 :E0_9_1 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E0_17_0" type="internal" x="3156.57" y="400.42" incLanes=":E0_7_0 D0E0.620.00_0 D0E0.620.00_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_9_0 :E0_9_1 :E0_11_0 :E0_12_0 :E0_13_0 :E0_13_1"/>
    <junction id=":E0_18_0" type="internal" x="3150.42" y="393.43" incLanes=":E0_11_0 E1E0.620.00_0 E1E0.620.00_1" intLanes=":E0_0_0 :E0_1_0 :E0_1_1 :E0_5_0 :E0_5_1 :E0_7_0 :E0_13_0 :E0_13_1 :E0_15_0"/>
    <junction id=":E0_19_0" type="internal" x="3143.43" y="399.58" incLanes=":E0_15_0 right0E0.320.00_0 right0E0.320.00_1" intLanes=":E0_1_0 :E0_1_1 :E0_3_0 :E0_4_0 :E0_5_0 :E0_5_1 :E0_9_0 :E0_9_1 :E0_11_0"/>
    <junction id=":E1_16_0" type="internal" x="3149.58" y="1126.57" incLanes=":E1_3_0 E0E1.620.00_0 E0E1.620.00_1" intLanes=":E1_5_0 :E1_5_1 :E1_7_0 :E1_8_0 :E1_9_0 :E1_9_1 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_17_0" type="internal" x="3156.57" y="1120.42" incLanes=":E1_7_0 D1E1.620.00_0 D1E1.620.00_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_9_0 :E1_9_1 :E1_11_0 :E1_12_0 :E1_13_0 :E1_13_1"/>
    <junction id=":E1_18_0" type="internal" x="3150.42" y="1113.43" incLanes=":E1_11_0 top4E1.320.00_0 top4E1.320.00_1" intLanes=":E1_0_0 :E1_1_0 :E1_1_1 :E1_5_0 :E1_5_1 :E1_7_0 :E1_13_0 :E1_13_1 :E1_15_0"/>
    <junction id=":E1_19_0" type="internal" x="3143.43" y="1119.58" incLanes=":E1_15_0 right1E1.320.00_0 right1E1.320.00_1" intLanes=":E1_1_0 :E1_1_1 :E1_3_0 :E1_4_0 :E1_5_0 :E1_5_1 :E1_9_0 :E1_9_1 :E1_11_0"/>

    <connection from="A0A1" to="A0A1.620.00" fromLane="0" toLane="0" via=":A0A1.620.00_0_0" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.620.00" fromLane="1" toLane="1" via=":A0A1.620.00_0_1" dir="s" state="M"/>
    <connection from="A0A1" to="A0A1.620.00" fromLane="1" toLane="2" via=":A0A1.620.00_0_2" dir="s" state="M"/>
    <connection from="A0A1.620.00" to="A1B1" fromLane="0" toLane="0" via=":A1_8_0" tl="A1" linkIndex="8" dir="r" state="O"/>
    <connection from="A0A1.620.00" to="A1top0" fromLane="0" toLane="0" via=":A1_9_0" tl="A1" linkIndex="9" dir="s" state="O"/>
    <connection from="A0A1.620.00" to="A1top0" fromLane="1" toLane="1" via=":A1_9_1" tl="A1" linkIndex="10" dir="s" state="O"/>
    <connection from="A0A1.620.00" to="A1left1" fromLane="2" toLane="1" via=":A1_11_0" tl="A1" linkIndex="11" dir="l" state="o"/>
    <connection from="A0B0" to="A0B0.620.00" fromLane="0" toLane="0" via=":A0B0.620.00_0_0" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.620.00" fromLane="1" toLane="1" via=":A0B0.620.00_0_1" dir="s" state="M"/>
    <connection from="A0B0" to="A0B0.620.00" fromLane="1" toLane="2" via=":A0B0.620.00_0_2" dir="s" state="M"/>
    <connection from="A0B0.620.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_12_0" tl="B0" linkIndex="12" dir="r" state="o"/>
    <connection from="A0B0.620.00" to="B0C0" fromLane="0" toLane="0" via=":B0_13_0" tl="B0" linkIndex="13" dir="s" state="o"/>
    <connection from="A0B0.620.00" to="B0C0" fromLane="1" toLane="1" via=":B0_13_1" tl="B0" linkIndex="14" dir="s" state="o"/>
    <connection from="A0B0.620.00" to="B0B1" fromLane="2" toLane="1" via=":B0_15_0" tl="B0" linkIndex="15" dir="l" state="o"/>
    <connection from="A1A0" to="A1A0.620.00" fromLane="0" toLane="0" via=":A1A0.620.00_0_0" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.620.00" fromLane="1" toLane="1" via=":A1A0.620.00_0_1" dir="s" state="M"/>
    <connection from="A1A0" to="A1A0.620.00" fromLane="1" toLane="2" via=":A1A0.620.00_0_2" dir="s" state="M"/>
    <connection from="A1A0.620.00" to="A0left0" fromLane="0" toLane="0" via=":A0_0_0" tl="A0" linkIndex="0" dir="r" state="O"/>
    <connection from="A1A0.620.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_1_0" tl="A0" linkIndex="1" dir="s" state="O"/>
    <connection from="A1A0.620.00" to="A0bottom0" fromLane="1" toLane="1" via=":A0_1_1" tl="A0" linkIndex="2" dir="s" state="O"/>
    <connection from="A1A0.620.00" to="A0B0" fromLane="2" toLane="1" via=":A0_3_0" tl="A0" linkIndex="3" dir="l" state="o"/>
    <connection from="A1B1" to="A1B1.620.00" fromLane="0" toLane="0" via=":A1B1.620.00_0_0" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.620.00" fromLane="1" toLane="1" via=":A1B1.620.00_0_1" dir="s" state="M"/>
    <connection from="A1B1" to="A1B1.620.00" fromLane="1" toLane="2" via=":A1B1.620.00_0_2" dir="s" state="M"/>
    <connection from="A1B1.620.00" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" tl="B1" linkIndex="12" dir="r" state="o"/>
    <connection from="A1B1.620.00" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" tl="B1" linkIndex="13" dir="s" state="o"/>
    <connection from="A1B1.620.00" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" tl="B1" linkIndex="14" dir="s" state="o"/>
    <connection from="A1B1.620.00" to="B1top1" fromLane="2" toLane="1" via=":B1_15_0" tl="B1" linkIndex="15" dir="l" state="o"/>
    <connection from="B0A0" to="B0A0.620.00" fromLane="0" toLane="0" via=":B0A0.620.00_0_0" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.620.00" fromLane="1" toLane="1" via=":B0A0.620.00_0_1" dir="s" state="M"/>
    <connection from="B0A0" to="B0A0.620.00" fromLane="1" toLane="2" via=":B0A0.620.00_0_2" dir="s" state="M"/>
    <connection from="B0A0.620.00" to="A0A1" fromLane="0" toLane="0" via=":A0_4_0" tl="A0" linkIndex="4" dir="r" state="o"/>
    <connection from="B0A0.620.00" to="A0left0" fromLane="0" toLane="0" via=":A0_5_0" tl="A0" linkIndex="5" dir="s" state="o"/>
    <connection from="B0A0.620.00" to="A0left0" fromLane="1" toLane="1" via=":A0_5_1" tl="A0" linkIndex="6" dir="s" state="o"/>
    <connection from="B0A0.620.00" to="A0bottom0" fromLane="2" toLane="1" via=":A0_7_0" tl="A0" linkIndex="7" dir="l" state="o"/>
    <connection from="B0B1" to="B0B1.620.00" fromLane="0" toLane="0" via=":B0B1.620.00_0_0" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.620.00" fromLane="1" toLane="1" via=":B0B1.620.00_0_1" dir="s" state="M"/>
    <connection from="B0B1" to="B0B1.620.00" fromLane="1" toLane="2" via=":B0B1.620.00_0_2" dir="s" state="M"/>
    <connection from="B0B1.620.00" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" tl="B1" linkIndex="8" dir="r" state="O"/>
    <connection from="B0B1.620.00" to="B1top1" fromLane="0" toLane="0" via=":B1_9_0" tl="B1" linkIndex="9" dir="s" state="O"/>
    <connection from="B0B1.620.00" to="B1top1" fromLane="1" toLane="1" via=":B1_9_1" tl="B1" linkIndex="10" dir="s" state="O"/>
    <connection from="B0B1.620.00" to="B1A1" fromLane="2" toLane="1" via=":B1_11_0" tl="B1" linkIndex="11" dir="l" state="o"/>
    <connection from="B0C0" to="B0C0.620.00" fromLane="0" toLane="0" via=":B0C0.620.00_0_0" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.620.00" fromLane="1" toLane="1" via=":B0C0.620.00_0_1" dir="s" state="M"/>
    <connection from="B0C0" to="B0C0.620.00" fromLane="1" toLane="2" via=":B0C0.620.00_0_2" dir="s" state="M"/>
    <connection from="B0C0.620.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_12_0" tl="C0" linkIndex="12" dir="r" state="o"/>
    <connection from="B0C0.620.00" to="C0D0" fromLane="0" toLane="0" via=":C0_13_0" tl="C0" linkIndex="13" dir="s" state="o"/>
    <connection from="B0C0.620.00" to="C0D0" fromLane="1" toLane="1" via=":C0_13_1" tl="C0" linkIndex="14" dir="s" state="o"/>
    <connection from="B0C0.620.00" to="C0C1" fromLane="2" toLane="1" via=":C0_15_0" tl="C0" linkIndex="15" dir="l" state="o"/>
    <connection from="B1A1" to="B1A1.620.00" fromLane="0" toLane="0" via=":B1A1.620.00_0_0" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.620.00" fromLane="1" toLane="1" via=":B1A1.620.00_0_1" dir="s" state="M"/>
    <connection from="B1A1" to="B1A1.620.00" fromLane="1" toLane="2" via=":B1A1.620.00_0_2" dir="s" state="M"/>
    <connection from="B1A1.620.00" to="A1top0" fromLane="0" toLane="0" via=":A1_4_0" tl="A1" linkIndex="4" dir="r" state="o"/>
    <connection from="B1A1.620.00" to="A1left1" fromLane="0" toLane="0" via=":A1_5_0" tl="A1" linkIndex="5" dir="s" state="o"/>
    <connection from="B1A1.620.00" to="A1left1" fromLane="1" toLane="1" via=":A1_5_1" tl="A1" linkIndex="6" dir="s" state="o"/>
    <connection from="B1A1.620.00" to="A1A0" fromLane="2" toLane="1" via=":A1_7_0" tl="A1" linkIndex="7" dir="l" state="o"/>
    <connection from="B1B0" to="B1B0.620.00" fromLane="0" toLane="0" via=":B1B0.620.00_0_0" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.620.00" fromLane="1" toLane="1" via=":B1B0.620.00_0_1" dir="s" state="M"/>
    <connection from="B1B0" to="B1B0.620.00" fromLane="1" toLane="2" via=":B1B0.620.00_0_2" dir="s" state="M"/>
    <connection from="B1B0.620.00" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" tl="B0" linkIndex="0" dir="r" state="O"/>
    <connection from="B1B0.620.00" to="B0bottom1" fromLane="0" toLane="0" via=":B0_1_0" tl="B0" linkIndex="1" dir="s" state="O"/>
    <connection from="B1B0.620.00" to="B0bottom1" fromLane="1" toLane="1" via=":B0_1_1" tl="B0" linkIndex="2" dir="s" state="O"/>
    <connection from="B1B0.620.00" to="B0C0" fromLane="2" toLane="1" via=":B0_3_0" tl="B0" linkIndex="3" dir="l" state="o"/>
    <connection from="B1C1" to="B1C1.620.00" fromLane="0" toLane="0" via=":B1C1.620.00_0_0" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.620.00" fromLane="1" toLane="1" via=":B1C1.620.00_0_1" dir="s" state="M"/>
    <connection from="B1C1" to="B1C1.620.00" fromLane="1" toLane="2" via=":B1C1.620.00_0_2" dir="s" state="M"/>
    <connection from="B1C1.620.00" to="C1C0" fromLane="0" toLane="0" via=":C1_12_0" tl="C1" linkIndex="12" dir="r" state="o"/>
    <connection from="B1C1.620.00" to="C1D1" fromLane="0" toLane="0" via=":C1_13_0" tl="C1" linkIndex="13" dir="s" state="o"/>
    <connection from="B1C1.620.00" to="C1D1" fromLane="1" toLane="1" via=":C1_13_1" tl="C1" linkIndex="14" dir="s" state="o"/>
    <connection from="B1C1.620.00" to="C1top2" fromLane="2" toLane="1" via=":C1_15_0" tl="C1" linkIndex="15" dir="l" state="o"/>
    <connection from="C0B0" to="C0B0.620.00" fromLane="0" toLane="0" via=":C0B0.620.00_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.620.00" fromLane="1" toLane="1" via=":C0B0.620.00_0_1" dir="s" state="M"/>
    <connection from="C0B0" to="C0B0.620.00" fromLane="1" toLane="2" via=":C0B0.620.00_0_2" dir="s" state="M"/>
    <connection from="C0B0.620.00" to="B0B1" fromLane="0" toLane="0" via=":B0_4_0" tl="B0" linkIndex="4" dir="r" state="o"/>
    <connection from="C0B0.620.00" to="B0A0" fromLane="0" toLane="0" via=":B0_5_0" tl="B0" linkIndex="5" dir="s" state="o"/>
    <connection from="C0B0.620.00" to="B0A0" fromLane="1" toLane="1" via=":B0_5_1" tl="B0" linkIndex="6" dir="s" state="o"/>
    <connection from="C0B0.620.00" to="B0bottom1" fromLane="2" toLane="1" via=":B0_7_0" tl="B0" linkIndex="7" dir="l" state="o"/>
    <connection from="C0C1" to="C0C1.620.00" fromLane="0" toLane="0" via=":C0C1.620.00_0_0" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.620.00" fromLane="1" toLane="1" via=":C0C1.620.00_0_1" dir="s" state="M"/>
    <connection from="C0C1" to="C0C1.620.00" fromLane="1" toLane="2" via=":C0C1.620.00_0_2" dir="s" state="M"/>
    <connection from="C0C1.620.00" to="C1D1" fromLane="0" toLane="0" via=":C1_8_0" tl="C1" linkIndex="8" dir="r" state="O"/>
    <connection from="C0C1.620.00" to="C1top2" fromLane="0" toLane="0" via=":C1_9_0" tl="C1" linkIndex="9" dir="s" state="O"/>
    <connection from="C0C1.620.00" to="C1top2" fromLane="1" toLane="1" via=":C1_9_1" tl="C1" linkIndex="10" dir="s" state="O"/>
    <connection from="C0C1.620.00" to="C1B1" fromLane="2" toLane="1" via=":C1_11_0" tl="C1" linkIndex="11" dir="l" state="o"/>
    <connection from="C0D0" to="C0D0.620.00" fromLane="0" toLane="0" via=":C0D0.620.00_0_0" dir="s" state="M"/>
    <connection from="C0D0" to="C0D0.620.00" fromLane="1" toLane="1" via=":C0D0.620.00_0_1" dir="s" state="M"/>
    <connection from="C0D0" to="C0D0.620.00" fromLane="1" toLane="2" via=":C0D0.620.00_0_2" dir="s" state="M"/>
    <connection from="C0D0.620.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_12_0" tl="D0" linkIndex="12" dir="r" state="o"/>
    <connection from="C0D0.620.00" to="D0E0" fromLane="0" toLane="0" via=":D0_13_0" tl="D0" linkIndex="13" dir="s" state="o"/>
    <connection from="C0D0.620.00" to="D0E0" fromLane="1" toLane="1" via=":D0_13_1" tl="D0" linkIndex="14" dir="s" state="o"/>
    <connection from="C0D0.620.00" to="D0D1" fromLane="2" toLane="1" via=":D0_15_0" tl="D0" linkIndex="15" dir="l" state="o"/>
    <connection from="C1B1" to="C1B1.620.00" fromLane="0" toLane="0" via=":C1B1.620.00_0_0" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.620.00" fromLane="1" toLane="1" via=":C1B1.620.00_0_1" dir="s" state="M"/>
    <connection from="C1B1" to="C1B1.620.00" fromLane="1" toLane="2" via=":C1B1.620.00_0_2" dir="s" state="M"/>
    <connection from="C1B1.620.00" to="B1top1" fromLane="0" toLane="0" via=":B1_4_0" tl="B1" linkIndex="4" dir="r" state="o"/>
    <connection from="C1B1.620.00" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" tl="B1" linkIndex="5" dir="s" state="o"/>
    <connection from="C1B1.620.00" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" tl="B1" linkIndex="6" dir="s" state="o"/>
    <connection from="C1B1.620.00" to="B1B0" fromLane="2" toLane="1" via=":B1_7_0" tl="B1" linkIndex="7" dir="l" state="o"/>
    <connection from="C1C0" to="C1C0.620.00" fromLane="0" toLane="0" via=":C1C0.620.00_0_0" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.620.00" fromLane="1" toLane="1" via=":C1C0.620.00_0_1" dir="s" state="M"/>
    <connection from="C1C0" to="C1C0.620.00" fromLane="1" toLane="2" via=":C1C0.620.00_0_2" dir="s" state="M"/>
    <connection from="C1C0.620.00" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" tl="C0" linkIndex="0" dir="r" state="O"/>
    <connection from="C1C0.620.00" to="C0bottom2" fromLane="0" toLane="0" via=":C0_1_0" tl="C0" linkIndex="1" dir="s" state="O"/>
    <connection from="C1C0.620.00" to="C0bottom2" fromLane="1" toLane="1" via=":C0_1_1" tl="C0" linkIndex="2" dir="s" state="O"/>
    <connection from="C1C0.620.00" to="C0D0" fromLane="2" toLane="1" via=":C0_3_0" tl="C0" linkIndex="3" dir="l" state="o"/>
    <connection from="C1D1" to="C1D1.620.00" fromLane="0" toLane="0" via=":C1D1.620.00_0_0" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.620.00" fromLane="1" toLane="1" via=":C1D1.620.00_0_1" dir="s" state="M"/>
    <connection from="C1D1" to="C1D1.620.00" fromLane="1" toLane="2" via=":C1D1.620.00_0_2" dir="s" state="M"/>
    <connection from="C1D1.620.00" to="D1D0" fromLane="0" toLane="0" via=":D1_12_0" tl="D1" linkIndex="12" dir="r" state="o"/>
    <connection from="C1D1.620.00" to="D1E1" fromLane="0" toLane="0" via=":D1_13_0" tl="D1" linkIndex="13" dir="s" state="o"/>
    <connection from="C1D1.620.00" to="D1E1" fromLane="1" toLane="1" via=":D1_13_1" tl="D1" linkIndex="14" dir="s" state="o"/>
    <connection from="C1D1.620.00" to="D1top3" fromLane="2" toLane="1" via=":D1_15_0" tl="D1" linkIndex="15" dir="l" state="o"/>
    <connection from="D0C0" to="D0C0.620.00" fromLane="0" toLane="0" via=":D0C0.620.00_0_0" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.620.00" fromLane="1" toLane="1" via=":D0C0.620.00_0_1" dir="s" state="M"/>
    <connection from="D0C0" to="D0C0.620.00" fromLane="1" toLane="2" via=":D0C0.620.00_0_2" dir="s" state="M"/>
    <connection from="D0C0.620.00" to="C0C1" fromLane="0" toLane="0" via=":C0_4_0" tl="C0" linkIndex="4" dir="r" state="o"/>
    <connection from="D0C0.620.00" to="C0B0" fromLane="0" toLane="0" via=":C0_5_0" tl="C0" linkIndex="5" dir="s" state="o"/>
    <connection from="D0C0.620.00" to="C0B0" fromLane="1" toLane="1" via=":C0_5_1" tl="C0" linkIndex="6" dir="s" state="o"/>
    <connection from="D0C0.620.00" to="C0bottom2" fromLane="2" toLane="1" via=":C0_7_0" tl="C0" linkIndex="7" dir="l" state="o"/>
    <connection from="D0D1" to="D0D1.620.00" fromLane="0" toLane="0" via=":D0D1.620.00_0_0" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.620.00" fromLane="1" toLane="1" via=":D0D1.620.00_0_1" dir="s" state="M"/>
    <connection from="D0D1" to="D0D1.620.00" fromLane="1" toLane="2" via=":D0D1.620.00_0_2" dir="s" state="M"/>
    <connection from="D0D1.620.00" to="D1E1" fromLane="0" toLane="0" via=":D1_8_0" tl="D1" linkIndex="8" dir="r" state="O"/>
    <connection from="D0D1.620.00" to="D1top3" fromLane="0" toLane="0" via=":D1_9_0" tl="D1" linkIndex="9" dir="s" state="O"/>
    <connection from="D0D1.620.00" to="D1top3" fromLane="1" toLane="1" via=":D1_9_1" tl="D1" linkIndex="10" dir="s" state="O"/>
    <connection from="D0D1.620.00" to="D1C1" fromLane="2" toLane="1" via=":D1_11_0" tl="D1" linkIndex="11" dir="l" state="o"/>
    <connection from="D0E0" to="D0E0.620.00" fromLane="0" toLane="0" via=":D0E0.620.00_0_0" dir="s" state="M"/>
    <connection from="D0E0" to="D0E0.620.00" fromLane="1" toLane="1" via=":D0E0.620.00_0_1" dir="s" state="M"/>
    <connection from="D0E0" to="D0E0.620.00" fromLane="1" toLane="2" via=":D0E0.620.00_0_2" dir="s" state="M"/>
    <connection from="D0E0.620.00" to="E0bottom4" fromLane="0" toLane="0" via=":E0_12_0" tl="E0" linkIndex="12" dir="r" state="o"/>
    <connection from="D0E0.620.00" to="E0right0" fromLane="0" toLane="0" via=":E0_13_0" tl="E0" linkIndex="13" dir="s" state="o"/>
    <connection from="D0E0.620.00" to="E0right0" fromLane="1" toLane="1" via=":E0_13_1" tl="E0" linkIndex="14" dir="s" state="o"/>
    <connection from="D0E0.620.00" to="E0E1" fromLane="2" toLane="1" via=":E0_15_0" tl="E0" linkIndex="15" dir="l" state="o"/>
    <connection from="D1C1" to="D1C1.620.00" fromLane="0" toLane="0" via=":D1C1.620.00_0_0" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.620.00" fromLane="1" toLane="1" via=":D1C1.620.00_0_1" dir="s" state="M"/>
    <connection from="D1C1" to="D1C1.620.00" fromLane="1" toLane="2" via=":D1C1.620.00_0_2" dir="s" state="M"/>
    <connection from="D1C1.620.00" to="C1top2" fromLane="0" toLane="0" via=":C1_4_0" tl="C1" linkIndex="4" dir="r" state="o"/>
    <connection from="D1C1.620.00" to="C1B1" fromLane="0" toLane="0" via=":C1_5_0" tl="C1" linkIndex="5" dir="s" state="o"/>
    <connection from="D1C1.620.00" to="C1B1" fromLane="1" toLane="1" via=":C1_5_1" tl="C1" linkIndex="6" dir="s" state="o"/>
    <connection from="D1C1.620.00" to="C1C0" fromLane="2" toLane="1" via=":C1_7_0" tl="C1" linkIndex="7" dir="l" state="o"/>
    <connection from="D1D0" to="D1D0.620.00" fromLane="0" toLane="0" via=":D1D0.620.00_0_0" dir="s" state="M"/>
    <connection from="D1D0" to="D1D0.620.00" fromLane="1" toLane="1" via=":D1D0.620.00_0_1" dir="s" state="M"/>
    <connection from="D1D0" to="D1D0.620.00" fromLane="1" toLane="2" via=":D1D0.620.00_0_2" dir="s" state="M"/>
    <connection from="D1D0.620.00" to="D0C0" fromLane="0" toLane="0" via=":D0_0_0" tl="D0" linkIndex="0" dir="r" state="O"/>
    <connection from="D1D0.620.00" to="D0bottom3" fromLane="0" toLane="0" via=":D0_1_0" tl="D0" linkIndex="1" dir="s" state="O"/>
    <connection from="D1D0.620.00" to="D0bottom3" fromLane="1" toLane="1" via=":D0_1_1" tl="D0" linkIndex="2" dir="s" state="O"/>
    <connection from="D1D0.620.00" to="D0E0" fromLane="2" toLane="1" via=":D0_3_0" tl="D0" linkIndex="3" dir="l" state="o"/>
    <connection from="D1E1" to="D1E1.620.00" fromLane="0" toLane="0" via=":D1E1.620.00_0_0" dir="s" state="M"/>
    <connection from="D1E1" to="D1E1.620.00" fromLane="1" toLane="1" via=":D1E1.620.00_0_1" dir="s" state="M"/>
    <connection from="D1E1" to="D1E1.620.00" fromLane="1" toLane="2" via=":D1E1.620.00_0_2" dir="s" state="M"/>
    <connection from="D1E1.620.00" to="E1E0" fromLane="0" toLane="0" via=":E1_12_0" tl="E1" linkIndex="12" dir="r" state="o"/>
    <connection from="D1E1.620.00" to="E1right1" fromLane="0" toLane="0" via=":E1_13_0" tl="E1" linkIndex="13" dir="s" state="o"/>
    <connection from="D1E1.620.00" to="E1right1" fromLane="1" toLane="1" via=":E1_13_1" tl="E1" linkIndex="14" dir="s" state="o"/>
    <connection from="D1E1.620.00" to="E1top4" fromLane="2" toLane="1" via=":E1_15_0" tl="E1" linkIndex="15" dir="l" state="o"/>
    <connection from="E0D0" to="E0D0.620.00" fromLane="0" toLane="0" via=":E0D0.620.00_0_0" dir="s" state="M"/>
    <connection from="E0D0" to="E0D0.620.00" fromLane="1" toLane="1" via=":E0D0.620.00_0_1" dir="s" state="M"/>
    <connection from="E0D0" to="E0D0.620.00" fromLane="1" toLane="2" via=":E0D0.620.00_0_2" dir="s" state="M"/>
    <connection from="E0D0.620.00" to="D0D1" fromLane="0" toLane="0" via=":D0_4_0" tl="D0" linkIndex="4" dir="r" state="o"/>
    <connection from="E0D0.620.00" to="D0C0" fromLane="0" toLane="0" via=":D0_5_0" tl="D0" linkIndex="5" dir="s" state="o"/>
    <connection from="E0D0.620.00" to="D0C0" fromLane="1" toLane="1" via=":D0_5_1" tl="D0" linkIndex="6" dir="s" state="o"/>
    <connection from="E0D0.620.00" to="D0bottom3" fromLane="2" toLane="1" via=":D0_7_0" tl="D0" linkIndex="7" dir="l" state="o"/>
    <connection from="E0E1" to="E0E1.620.00" fromLane="0" toLane="0" via=":E0E1.620.00_0_0" dir="s" state="M"/>
    <connection from="E0E1" to="E0E1.620.00" fromLane="1" toLane="1" via=":E0E1.620.00_0_1" dir="s" state="M"/>
    <connection from="E0E1" to="E0E1.620.00" fromLane="1" toLane="2" via=":E0E1.620.00_0_2" dir="s" state="M"/>
    <connection from="E0E1.620.00" to="E1right1" fromLane="0" toLane="0" via=":E1_8_0" tl="E1" linkIndex="8" dir="r" state="O"/>
    <connection from="E0E1.620.00" to="E1top4" fromLane="0" toLane="0" via=":E1_9_0" tl="E1" linkIndex="9" dir="s" state="O"/>
    <connection from="E0E1.620.00" to="E1top4" fromLane="1" toLane="1" via=":E1_9_1" tl="E1" linkIndex="10" dir="s" state="O"/>
    <connection from="E0E1.620.00" to="E1D1" fromLane="2" toLane="1" via=":E1_11_0" tl="E1" linkIndex="11" dir="l" state="o"/>
    <connection from="E1D1" to="E1D1.620.00" fromLane="0" toLane="0" via=":E1D1.620.00_0_0" dir="s" state="M"/>
    <connection from="E1D1" to="E1D1.620.00" fromLane="1" toLane="1" via=":E1D1.620.00_0_1" dir="s" state="M"/>
    <connection from="E1D1" to="E1D1.620.00" fromLane="1" toLane="2" via=":E1D1.620.00_0_2" dir="s" state="M"/>
    <connection from="E1D1.620.00" to="D1top3" fromLane="0" toLane="0" via=":D1_4_0" tl="D1" linkIndex="4" dir="r" state="o"/>
    <connection from="E1D1.620.00" to="D1C1" fromLane="0" toLane="0" via=":D1_5_0" tl="D1" linkIndex="5" dir="s" state="o"/>
    <connection from="E1D1.620.00" to="D1C1" fromLane="1" toLane="1" via=":D1_5_1" tl="D1" linkIndex="6" dir="s" state="o"/>
    <connection from="E1D1.620.00" to="D1D0" fromLane="2" toLane="1" via=":D1_7_0" tl="D1" linkIndex="7" dir="l" state="o"/>
    <connection from="E1E0" to="E1E0.620.00" fromLane="0" toLane="0" via=":E1E0.620.00_0_0" dir="s" state="M"/>
    <connection from="E1E0" to="E1E0.620.00" fromLane="1" toLane="1" via=":E1E0.620.00_0_1" dir="s" state="M"/>
    <connection from="E1E0" to="E1E0.620.00" fromLane="1" toLane="2" via=":E1E0.620.00_0_2" dir="s" state="M"/>
    <connection from="E1E0.620.00" to="E0D0" fromLane="0" toLane="0" via=":E0_0_0" tl="E0" linkIndex="0" dir="r" state="O"/>
    <connection from="E1E0.620.00" to="E0bottom4" fromLane="0" toLane="0" via=":E0_1_0" tl="E0" linkIndex="1" dir="s" state="O"/>
    <connection from="E1E0.620.00" to="E0bottom4" fromLane="1" toLane="1" via=":E0_1_1" tl="E0" linkIndex="2" dir="s" state="O"/>
    <connection from="E1E0.620.00" to="E0right0" fromLane="2" toLane="1" via=":E0_3_0" tl="E0" linkIndex="3" dir="l" state="o"/>
    <connection from="bottom0A0" to="bottom0A0.320.00" fromLane="0" toLane="0" via=":bottom0A0.320.00_0_0" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.320.00" fromLane="1" toLane="1" via=":bottom0A0.320.00_0_1" dir="s" state="M"/>
    <connection from="bottom0A0" to="bottom0A0.320.00" fromLane="1" toLane="2" via=":bottom0A0.320.00_0_2" dir="s" state="M"/>
    <connection from="bottom0A0.320.00" to="A0B0" fromLane="0" toLane="0" via=":A0_8_0" tl="A0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom0A0.320.00" to="A0A1" fromLane="0" toLane="0" via=":A0_9_0" tl="A0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom0A0.320.00" to="A0A1" fromLane="1" toLane="1" via=":A0_9_1" tl="A0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom0A0.320.00" to="A0left0" fromLane="2" toLane="1" via=":A0_11_0" tl="A0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom1B0" to="bottom1B0.320.00" fromLane="0" toLane="0" via=":bottom1B0.320.00_0_0" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.320.00" fromLane="1" toLane="1" via=":bottom1B0.320.00_0_1" dir="s" state="M"/>
    <connection from="bottom1B0" to="bottom1B0.320.00" fromLane="1" toLane="2" via=":bottom1B0.320.00_0_2" dir="s" state="M"/>
    <connection from="bottom1B0.320.00" to="B0C0" fromLane="0" toLane="0" via=":B0_8_0" tl="B0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom1B0.320.00" to="B0B1" fromLane="0" toLane="0" via=":B0_9_0" tl="B0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom1B0.320.00" to="B0B1" fromLane="1" toLane="1" via=":B0_9_1" tl="B0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom1B0.320.00" to="B0A0" fromLane="2" toLane="1" via=":B0_11_0" tl="B0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom2C0" to="bottom2C0.320.00" fromLane="0" toLane="0" via=":bottom2C0.320.00_0_0" dir="s" state="M"/>
    <connection from="bottom2C0" to="bottom2C0.320.00" fromLane="1" toLane="1" via=":bottom2C0.320.00_0_1" dir="s" state="M"/>
    <connection from="bottom2C0" to="bottom2C0.320.00" fromLane="1" toLane="2" via=":bottom2C0.320.00_0_2" dir="s" state="M"/>
    <connection from="bottom2C0.320.00" to="C0D0" fromLane="0" toLane="0" via=":C0_8_0" tl="C0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom2C0.320.00" to="C0C1" fromLane="0" toLane="0" via=":C0_9_0" tl="C0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom2C0.320.00" to="C0C1" fromLane="1" toLane="1" via=":C0_9_1" tl="C0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom2C0.320.00" to="C0B0" fromLane="2" toLane="1" via=":C0_11_0" tl="C0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom3D0" to="bottom3D0.320.00" fromLane="0" toLane="0" via=":bottom3D0.320.00_0_0" dir="s" state="M"/>
    <connection from="bottom3D0" to="bottom3D0.320.00" fromLane="1" toLane="1" via=":bottom3D0.320.00_0_1" dir="s" state="M"/>
    <connection from="bottom3D0" to="bottom3D0.320.00" fromLane="1" toLane="2" via=":bottom3D0.320.00_0_2" dir="s" state="M"/>
    <connection from="bottom3D0.320.00" to="D0E0" fromLane="0" toLane="0" via=":D0_8_0" tl="D0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom3D0.320.00" to="D0D1" fromLane="0" toLane="0" via=":D0_9_0" tl="D0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom3D0.320.00" to="D0D1" fromLane="1" toLane="1" via=":D0_9_1" tl="D0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom3D0.320.00" to="D0C0" fromLane="2" toLane="1" via=":D0_11_0" tl="D0" linkIndex="11" dir="l" state="o"/>
    <connection from="bottom4E0" to="bottom4E0.320.00" fromLane="0" toLane="0" via=":bottom4E0.320.00_0_0" dir="s" state="M"/>
    <connection from="bottom4E0" to="bottom4E0.320.00" fromLane="1" toLane="1" via=":bottom4E0.320.00_0_1" dir="s" state="M"/>
    <connection from="bottom4E0" to="bottom4E0.320.00" fromLane="1" toLane="2" via=":bottom4E0.320.00_0_2" dir="s" state="M"/>
    <connection from="bottom4E0.320.00" to="E0right0" fromLane="0" toLane="0" via=":E0_8_0" tl="E0" linkIndex="8" dir="r" state="O"/>
    <connection from="bottom4E0.320.00" to="E0E1" fromLane="0" toLane="0" via=":E0_9_0" tl="E0" linkIndex="9" dir="s" state="O"/>
    <connection from="bottom4E0.320.00" to="E0E1" fromLane="1" toLane="1" via=":E0_9_1" tl="E0" linkIndex="10" dir="s" state="O"/>
    <connection from="bottom4E0.320.00" to="E0D0" fromLane="2" toLane="1" via=":E0_11_0" tl="E0" linkIndex="11" dir="l" state="o"/>
    <connection from="left0A0" to="left0A0.320.00" fromLane="0" toLane="0" via=":left0A0.320.00_0_0" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.320.00" fromLane="1" toLane="1" via=":left0A0.320.00_0_1" dir="s" state="M"/>
    <connection from="left0A0" to="left0A0.320.00" fromLane="1" toLane="2" via=":left0A0.320.00_0_2" dir="s" state="M"/>
    <connection from="left0A0.320.00" to="A0bottom0" fromLane="0" toLane="0" via=":A0_12_0" tl="A0" linkIndex="12" dir="r" state="o"/>
    <connection from="left0A0.320.00" to="A0B0" fromLane="0" toLane="0" via=":A0_13_0" tl="A0" linkIndex="13" dir="s" state="o"/>
    <connection from="left0A0.320.00" to="A0B0" fromLane="1" toLane="1" via=":A0_13_1" tl="A0" linkIndex="14" dir="s" state="o"/>
    <connection from="left0A0.320.00" to="A0A1" fromLane="2" toLane="1" via=":A0_15_0" tl="A0" linkIndex="15" dir="l" state="o"/>
    <connection from="left1A1" to="left1A1.320.00" fromLane="0" toLane="0" via=":left1A1.320.00_0_0" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.320.00" fromLane="1" toLane="1" via=":left1A1.320.00_0_1" dir="s" state="M"/>
    <connection from="left1A1" to="left1A1.320.00" fromLane="1" toLane="2" via=":left1A1.320.00_0_2" dir="s" state="M"/>
    <connection from="left1A1.320.00" to="A1A0" fromLane="0" toLane="0" via=":A1_12_0" tl="A1" linkIndex="12" dir="r" state="o"/>
    <connection from="left1A1.320.00" to="A1B1" fromLane="0" toLane="0" via=":A1_13_0" tl="A1" linkIndex="13" dir="s" state="o"/>
    <connection from="left1A1.320.00" to="A1B1" fromLane="1" toLane="1" via=":A1_13_1" tl="A1" linkIndex="14" dir="s" state="o"/>
    <connection from="left1A1.320.00" to="A1top0" fromLane="2" toLane="1" via=":A1_15_0" tl="A1" linkIndex="15" dir="l" state="o"/>
    <connection from="right0E0" to="right0E0.320.00" fromLane="0" toLane="0" via=":right0E0.320.00_0_0" dir="s" state="M"/>
    <connection from="right0E0" to="right0E0.320.00" fromLane="1" toLane="1" via=":right0E0.320.00_0_1" dir="s" state="M"/>
    <connection from="right0E0" to="right0E0.320.00" fromLane="1" toLane="2" via=":right0E0.320.00_0_2" dir="s" state="M"/>
    <connection from="right0E0.320.00" to="E0E1" fromLane="0" toLane="0" via=":E0_4_0" tl="E0" linkIndex="4" dir="r" state="o"/>
    <connection from="right0E0.320.00" to="E0D0" fromLane="0" toLane="0" via=":E0_5_0" tl="E0" linkIndex="5" dir="s" state="o"/>
    <connection from="right0E0.320.00" to="E0D0" fromLane="1" toLane="1" via=":E0_5_1" tl="E0" linkIndex="6" dir="s" state="o"/>
    <connection from="right0E0.320.00" to="E0bottom4" fromLane="2" toLane="1" via=":E0_7_0" tl="E0" linkIndex="7" dir="l" state="o"/>
    <connection from="right1E1" to="right1E1.320.00" fromLane="0" toLane="0" via=":right1E1.320.00_0_0" dir="s" state="M"/>
    <connection from="right1E1" to="right1E1.320.00" fromLane="1" toLane="1" via=":right1E1.320.00_0_1" dir="s" state="M"/>
    <connection from="right1E1" to="right1E1.320.00" fromLane="1" toLane="2" via=":right1E1.320.00_0_2" dir="s" state="M"/>
    <connection from="right1E1.320.00" to="E1top4" fromLane="0" toLane="0" via=":E1_4_0" tl="E1" linkIndex="4" dir="r" state="o"/>
    <connection from="right1E1.320.00" to="E1D1" fromLane="0" toLane="0" via=":E1_5_0" tl="E1" linkIndex="5" dir="s" state="o"/>
    <connection from="right1E1.320.00" to="E1D1" fromLane="1" toLane="1" via=":E1_5_1" tl="E1" linkIndex="6" dir="s" state="o"/>
    <connection from="right1E1.320.00" to="E1E0" fromLane="2" toLane="1" via=":E1_7_0" tl="E1" linkIndex="7" dir="l" state="o"/>
    <connection from="top0A1" to="top0A1.320.00" fromLane="0" toLane="0" via=":top0A1.320.00_0_0" dir="s" state="M"/>
    <connection from="top0A1" to="top0A1.320.00" fromLane="1" toLane="1" via=":top0A1.320.00_0_1" dir="s" state="M"/>
    <connection from="top0A1" to="top0A1.320.00" fromLane="1" toLane="2" via=":top0A1.320.00_0_2" dir="s" state="M"/>
    <connection from="top0A1.320.00" to="A1left1" fromLane="0" toLane="0" via=":A1_0_0" tl="A1" linkIndex="0" dir="r" state="O"/>
    <connection from="top0A1.320.00" to="A1A0" fromLane="0" toLane="0" via=":A1_1_0" tl="A1" linkIndex="1" dir="s" state="O"/>
    <connection from="top0A1.320.00" to="A1A0" fromLane="1" toLane="1" via=":A1_1_1" tl="A1" linkIndex="2" dir="s" state="O"/>
    <connection from="top0A1.320.00" to="A1B1" fromLane="2" toLane="1" via=":A1_3_0" tl="A1" linkIndex="3" dir="l" state="o"/>
    <connection from="top1B1" to="top1B1.320.00" fromLane="0" toLane="0" via=":top1B1.320.00_0_0" dir="s" state="M"/>
    <connection from="top1B1" to="top1B1.320.00" fromLane="1" toLane="1" via=":top1B1.320.00_0_1" dir="s" state="M"/>
    <connection from="top1B1" to="top1B1.320.00" fromLane="1" toLane="2" via=":top1B1.320.00_0_2" dir="s" state="M"/>
    <connection from="top1B1.320.00" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" tl="B1" linkIndex="0" dir="r" state="O"/>
    <connection from="top1B1.320.00" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" tl="B1" linkIndex="1" dir="s" state="O"/>
    <connection from="top1B1.320.00" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" tl="B1" linkIndex="2" dir="s" state="O"/>
    <connection from="top1B1.320.00" to="B1C1" fromLane="2" toLane="1" via=":B1_3_0" tl="B1" linkIndex="3" dir="l" state="o"/>
    <connection from="top2C1" to="top2C1.320.00" fromLane="0" toLane="0" via=":top2C1.320.00_0_0" dir="s" state="M"/>
    <connection from="top2C1" to="top2C1.320.00" fromLane="1" toLane="1" via=":top2C1.320.00_0_1" dir="s" state="M"/>
    <connection from="top2C1" to="top2C1.320.00" fromLane="1" toLane="2" via=":top2C1.320.00_0_2" dir="s" state="M"/>
    <connection from="top2C1.320.00" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" tl="C1" linkIndex="0" dir="r" state="O"/>
    <connection from="top2C1.320.00" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" tl="C1" linkIndex="1" dir="s" state="O"/>
    <connection from="top2C1.320.00" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" tl="C1" linkIndex="2" dir="s" state="O"/>
    <connection from="top2C1.320.00" to="C1D1" fromLane="2" toLane="1" via=":C1_3_0" tl="C1" linkIndex="3" dir="l" state="o"/>
    <connection from="top3D1" to="top3D1.320.00" fromLane="0" toLane="0" via=":top3D1.320.00_0_0" dir="s" state="M"/>
    <connection from="top3D1" to="top3D1.320.00" fromLane="1" toLane="1" via=":top3D1.320.00_0_1" dir="s" state="M"/>
    <connection from="top3D1" to="top3D1.320.00" fromLane="1" toLane="2" via=":top3D1.320.00_0_2" dir="s" state="M"/>
    <connection from="top3D1.320.00" to="D1C1" fromLane="0" toLane="0" via=":D1_0_0" tl="D1" linkIndex="0" dir="r" state="O"/>
    <connection from="top3D1.320.00" to="D1D0" fromLane="0" toLane="0" via=":D1_1_0" tl="D1" linkIndex="1" dir="s" state="O"/>
    <connection from="top3D1.320.00" to="D1D0" fromLane="1" toLane="1" via=":D1_1_1" tl="D1" linkIndex="2" dir="s" state="O"/>
    <connection from="top3D1.320.00" to="D1E1" fromLane="2" toLane="1" via=":D1_3_0" tl="D1" linkIndex="3" dir="l" state="o"/>
    <connection from="top4E1" to="top4E1.320.00" fromLane="0" toLane="0" via=":top4E1.320.00_0_0" dir="s" state="M"/>
    <connection from="top4E1" to="top4E1.320.00" fromLane="1" toLane="1" via=":top4E1.320.00_0_1" dir="s" state="M"/>
    <connection from="top4E1" to="top4E1.320.00" fromLane="1" toLane="2" via=":top4E1.320.00_0_2" dir="s" state="M"/>
    <connection from="top4E1.320.00" to="E1D1" fromLane="0" toLane="0" via=":E1_0_0" tl="E1" linkIndex="0" dir="r" state="O"/>
    <connection from="top4E1.320.00" to="E1E0" fromLane="0" toLane="0" via=":E1_1_0" tl="E1" linkIndex="1" dir="s" state="O"/>
    <connection from="top4E1.320.00" to="E1E0" fromLane="1" toLane="1" via=":E1_1_1" tl="E1" linkIndex="2" dir="s" state="O"/>
    <connection from="top4E1.320.00" to="E1right1" fromLane="2" toLane="1" via=":E1_3_0" tl="E1" linkIndex="3" dir="l" state="o"/>

    <connection from=":A0_0" to="A0left0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_1" to="A0bottom0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_3" to="A0B0" fromLane="0" toLane="1" via=":A0_16_0" dir="l" state="m"/>
    <connection from=":A0_16" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_4" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_5" to="A0left0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_7" to="A0bottom0" fromLane="0" toLane="1" via=":A0_17_0" dir="l" state="m"/>
    <connection from=":A0_17" to="A0bottom0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_8" to="A0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_9" to="A0A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_11" to="A0left0" fromLane="0" toLane="1" via=":A0_18_0" dir="l" state="m"/>
    <connection from=":A0_18" to="A0left0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_12" to="A0bottom0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_13" to="A0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0_15" to="A0A1" fromLane="0" toLane="1" via=":A0_19_0" dir="l" state="m"/>
    <connection from=":A0_19" to="A0A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0A1.620.00_0" to="A0A1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0A1.620.00_0" to="A0A1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0A1.620.00_0" to="A0A1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A0B0.620.00_0" to="A0B0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0B0.620.00_0" to="A0B0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A0B0.620.00_0" to="A0B0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1_0" to="A1left1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_1" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="1" via=":A1_16_0" dir="l" state="m"/>
    <connection from=":A1_16" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_4" to="A1top0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_5" to="A1left1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_7" to="A1A0" fromLane="0" toLane="1" via=":A1_17_0" dir="l" state="m"/>
    <connection from=":A1_17" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_9" to="A1top0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_9" to="A1top0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_11" to="A1left1" fromLane="0" toLane="1" via=":A1_18_0" dir="l" state="m"/>
    <connection from=":A1_18" to="A1left1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_13" to="A1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_15" to="A1top0" fromLane="0" toLane="1" via=":A1_19_0" dir="l" state="m"/>
    <connection from=":A1_19" to="A1top0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1A0.620.00_0" to="A1A0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1A0.620.00_0" to="A1A0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1A0.620.00_0" to="A1A0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":A1B1.620.00_0" to="A1B1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1B1.620.00_0" to="A1B1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1B1.620.00_0" to="A1B1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_1" to="B0bottom1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_3" to="B0C0" fromLane="0" toLane="1" via=":B0_16_0" dir="l" state="m"/>
    <connection from=":B0_16" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_4" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0bottom1" fromLane="0" toLane="1" via=":B0_17_0" dir="l" state="m"/>
    <connection from=":B0_17" to="B0bottom1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_8" to="B0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_9" to="B0B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_11" to="B0A0" fromLane="0" toLane="1" via=":B0_18_0" dir="l" state="m"/>
    <connection from=":B0_18" to="B0A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_12" to="B0bottom1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_13" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="1" via=":B0_19_0" dir="l" state="m"/>
    <connection from=":B0_19" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0A0.620.00_0" to="B0A0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0A0.620.00_0" to="B0A0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0A0.620.00_0" to="B0A0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0B1.620.00_0" to="B0B1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0B1.620.00_0" to="B0B1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0B1.620.00_0" to="B0B1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B0C0.620.00_0" to="B0C0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0C0.620.00_0" to="B0C0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0C0.620.00_0" to="B0C0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1top1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1top1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1top1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from=":B1_18" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1top1" fromLane="0" toLane="1" via=":B1_19_0" dir="l" state="m"/>
    <connection from=":B1_19" to="B1top1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1A1.620.00_0" to="B1A1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1A1.620.00_0" to="B1A1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1A1.620.00_0" to="B1A1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1B0.620.00_0" to="B1B0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1B0.620.00_0" to="B1B0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1B0.620.00_0" to="B1B0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":B1C1.620.00_0" to="B1C1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1C1.620.00_0" to="B1C1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1C1.620.00_0" to="B1C1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_1" to="C0bottom2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_3" to="C0D0" fromLane="0" toLane="1" via=":C0_16_0" dir="l" state="m"/>
    <connection from=":C0_16" to="C0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_5" to="C0B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_7" to="C0bottom2" fromLane="0" toLane="1" via=":C0_17_0" dir="l" state="m"/>
    <connection from=":C0_17" to="C0bottom2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_8" to="C0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_9" to="C0C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_11" to="C0B0" fromLane="0" toLane="1" via=":C0_18_0" dir="l" state="m"/>
    <connection from=":C0_18" to="C0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_12" to="C0bottom2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_13" to="C0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_15" to="C0C1" fromLane="0" toLane="1" via=":C0_19_0" dir="l" state="m"/>
    <connection from=":C0_19" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0B0.620.00_0" to="C0B0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0B0.620.00_0" to="C0B0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0B0.620.00_0" to="C0B0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0C1.620.00_0" to="C0C1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0C1.620.00_0" to="C0C1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0C1.620.00_0" to="C0C1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C0D0.620.00_0" to="C0D0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0D0.620.00_0" to="C0D0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0D0.620.00_0" to="C0D0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1D1" fromLane="0" toLane="1" via=":C1_16_0" dir="l" state="m"/>
    <connection from=":C1_16" to="C1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_4" to="C1top2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_7" to="C1C0" fromLane="0" toLane="1" via=":C1_17_0" dir="l" state="m"/>
    <connection from=":C1_17" to="C1C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_8" to="C1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_9" to="C1top2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_9" to="C1top2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_11" to="C1B1" fromLane="0" toLane="1" via=":C1_18_0" dir="l" state="m"/>
    <connection from=":C1_18" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_12" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_13" to="C1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_15" to="C1top2" fromLane="0" toLane="1" via=":C1_19_0" dir="l" state="m"/>
    <connection from=":C1_19" to="C1top2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1B1.620.00_0" to="C1B1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1B1.620.00_0" to="C1B1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1B1.620.00_0" to="C1B1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1C0.620.00_0" to="C1C0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1C0.620.00_0" to="C1C0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1C0.620.00_0" to="C1C0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":C1D1.620.00_0" to="C1D1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1D1.620.00_0" to="C1D1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1D1.620.00_0" to="C1D1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0_0" to="D0C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_1" to="D0bottom3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_3" to="D0E0" fromLane="0" toLane="1" via=":D0_16_0" dir="l" state="m"/>
    <connection from=":D0_16" to="D0E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_4" to="D0D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_5" to="D0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_7" to="D0bottom3" fromLane="0" toLane="1" via=":D0_17_0" dir="l" state="m"/>
    <connection from=":D0_17" to="D0bottom3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_8" to="D0E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_9" to="D0D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_11" to="D0C0" fromLane="0" toLane="1" via=":D0_18_0" dir="l" state="m"/>
    <connection from=":D0_18" to="D0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0_12" to="D0bottom3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0_13" to="D0E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0_15" to="D0D1" fromLane="0" toLane="1" via=":D0_19_0" dir="l" state="m"/>
    <connection from=":D0_19" to="D0D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D0C0.620.00_0" to="D0C0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0C0.620.00_0" to="D0C0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0C0.620.00_0" to="D0C0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0D1.620.00_0" to="D0D1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0D1.620.00_0" to="D0D1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0D1.620.00_0" to="D0D1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D0E0.620.00_0" to="D0E0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D0E0.620.00_0" to="D0E0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D0E0.620.00_0" to="D0E0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1_0" to="D1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_1" to="D1D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_3" to="D1E1" fromLane="0" toLane="1" via=":D1_16_0" dir="l" state="m"/>
    <connection from=":D1_16" to="D1E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_4" to="D1top3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_5" to="D1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_7" to="D1D0" fromLane="0" toLane="1" via=":D1_17_0" dir="l" state="m"/>
    <connection from=":D1_17" to="D1D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_8" to="D1E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_9" to="D1top3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_9" to="D1top3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_11" to="D1C1" fromLane="0" toLane="1" via=":D1_18_0" dir="l" state="m"/>
    <connection from=":D1_18" to="D1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1_12" to="D1D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1_13" to="D1E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1_15" to="D1top3" fromLane="0" toLane="1" via=":D1_19_0" dir="l" state="m"/>
    <connection from=":D1_19" to="D1top3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":D1C1.620.00_0" to="D1C1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1C1.620.00_0" to="D1C1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1C1.620.00_0" to="D1C1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1D0.620.00_0" to="D1D0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1D0.620.00_0" to="D1D0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1D0.620.00_0" to="D1D0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":D1E1.620.00_0" to="D1E1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D1E1.620.00_0" to="D1E1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":D1E1.620.00_0" to="D1E1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E0_0" to="E0D0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_1" to="E0bottom4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_3" to="E0right0" fromLane="0" toLane="1" via=":E0_16_0" dir="l" state="m"/>
    <connection from=":E0_16" to="E0right0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_4" to="E0E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_5" to="E0D0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_7" to="E0bottom4" fromLane="0" toLane="1" via=":E0_17_0" dir="l" state="m"/>
    <connection from=":E0_17" to="E0bottom4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_8" to="E0right0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_9" to="E0E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_11" to="E0D0" fromLane="0" toLane="1" via=":E0_18_0" dir="l" state="m"/>
    <connection from=":E0_18" to="E0D0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0_12" to="E0bottom4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0_13" to="E0right0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0_15" to="E0E1" fromLane="0" toLane="1" via=":E0_19_0" dir="l" state="m"/>
    <connection from=":E0_19" to="E0E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E0D0.620.00_0" to="E0D0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0D0.620.00_0" to="E0D0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0D0.620.00_0" to="E0D0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E0E1.620.00_0" to="E0E1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E0E1.620.00_0" to="E0E1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E0E1.620.00_0" to="E0E1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1_0" to="E1D1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_1" to="E1E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_3" to="E1right1" fromLane="0" toLane="1" via=":E1_16_0" dir="l" state="m"/>
    <connection from=":E1_16" to="E1right1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_4" to="E1top4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_5" to="E1D1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_7" to="E1E0" fromLane="0" toLane="1" via=":E1_17_0" dir="l" state="m"/>
    <connection from=":E1_17" to="E1E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_8" to="E1right1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_9" to="E1top4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_9" to="E1top4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_11" to="E1D1" fromLane="0" toLane="1" via=":E1_18_0" dir="l" state="m"/>
    <connection from=":E1_18" to="E1D1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1_12" to="E1E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_13" to="E1right1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1_15" to="E1top4" fromLane="0" toLane="1" via=":E1_19_0" dir="l" state="m"/>
    <connection from=":E1_19" to="E1top4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":E1D1.620.00_0" to="E1D1.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1D1.620.00_0" to="E1D1.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1D1.620.00_0" to="E1D1.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":E1E0.620.00_0" to="E1E0.620.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1E0.620.00_0" to="E1E0.620.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":E1E0.620.00_0" to="E1E0.620.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom0A0.320.00_0" to="bottom0A0.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom0A0.320.00_0" to="bottom0A0.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom0A0.320.00_0" to="bottom0A0.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom1B0.320.00_0" to="bottom1B0.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom1B0.320.00_0" to="bottom1B0.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom1B0.320.00_0" to="bottom1B0.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom2C0.320.00_0" to="bottom2C0.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom2C0.320.00_0" to="bottom2C0.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom2C0.320.00_0" to="bottom2C0.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom3D0.320.00_0" to="bottom3D0.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom3D0.320.00_0" to="bottom3D0.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom3D0.320.00_0" to="bottom3D0.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":bottom4E0.320.00_0" to="bottom4E0.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":bottom4E0.320.00_0" to="bottom4E0.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":bottom4E0.320.00_0" to="bottom4E0.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left0A0.320.00_0" to="left0A0.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left0A0.320.00_0" to="left0A0.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left0A0.320.00_0" to="left0A0.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":left1A1.320.00_0" to="left1A1.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":left1A1.320.00_0" to="left1A1.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":left1A1.320.00_0" to="left1A1.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right0E0.320.00_0" to="right0E0.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right0E0.320.00_0" to="right0E0.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right0E0.320.00_0" to="right0E0.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":right1E1.320.00_0" to="right1E1.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":right1E1.320.00_0" to="right1E1.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":right1E1.320.00_0" to="right1E1.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top0A1.320.00_0" to="top0A1.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top0A1.320.00_0" to="top0A1.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top0A1.320.00_0" to="top0A1.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top1B1.320.00_0" to="top1B1.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top1B1.320.00_0" to="top1B1.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top1B1.320.00_0" to="top1B1.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top2C1.320.00_0" to="top2C1.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top2C1.320.00_0" to="top2C1.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top2C1.320.00_0" to="top2C1.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top3D1.320.00_0" to="top3D1.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top3D1.320.00_0" to="top3D1.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top3D1.320.00_0" to="top3D1.320.00" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":top4E1.320.00_0" to="top4E1.320.00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":top4E1.320.00_0" to="top4E1.320.00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":top4E1.320.00_0" to="top4E1.320.00" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
