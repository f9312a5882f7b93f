<?xml version="1.0" encoding="UTF-8"?>



<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="grid3x5_0" depart="0.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1" depart="1.20" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2" depart="2.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_3" depart="3.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_4" depart="4.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_5" depart="6.00" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_6" depart="7.20" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_7" depart="8.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_8" depart="9.60" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_9" depart="10.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_10" depart="12.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_11" depart="13.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_12" depart="14.40" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_13" depart="15.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_14" depart="16.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_15" depart="18.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_16" depart="19.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_17" depart="20.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_18" depart="21.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_19" depart="22.80" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_20" depart="24.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_21" depart="25.20" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_22" depart="26.40" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_23" depart="27.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_24" depart="28.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_25" depart="30.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_26" depart="31.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_27" depart="32.40" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_28" depart="33.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_29" depart="34.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_30" depart="36.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_31" depart="37.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_32" depart="38.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_33" depart="39.60" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_34" depart="40.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_35" depart="42.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_36" depart="43.20" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_37" depart="44.40" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_38" depart="45.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_39" depart="46.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_40" depart="48.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_41" depart="49.20" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_42" depart="50.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_43" depart="51.60" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_44" depart="52.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_45" depart="54.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_46" depart="55.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_47" depart="56.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_48" depart="57.60" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_49" depart="58.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_50" depart="60.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_51" depart="61.20" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_52" depart="62.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_53" depart="63.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_54" depart="64.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_55" depart="66.00" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_56" depart="67.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_57" depart="68.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_58" depart="69.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_59" depart="70.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_60" depart="72.00" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_61" depart="73.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_62" depart="74.40" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_63" depart="75.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_64" depart="76.80" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_65" depart="78.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_66" depart="79.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_67" depart="80.40" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_68" depart="81.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_69" depart="82.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_70" depart="84.00" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_71" depart="85.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_72" depart="86.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_73" depart="87.60" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_74" depart="88.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_75" depart="90.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_76" depart="91.20" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_77" depart="92.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_78" depart="93.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_79" depart="94.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_80" depart="96.00" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_81" depart="97.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_82" depart="98.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_83" depart="99.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_84" depart="100.80" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_85" depart="102.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_86" depart="103.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_87" depart="104.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_88" depart="105.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_89" depart="106.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_90" depart="108.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_91" depart="109.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_92" depart="110.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_93" depart="111.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_94" depart="112.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_95" depart="114.00" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_96" depart="115.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_97" depart="116.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_98" depart="117.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_99" depart="118.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_100" depart="120.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_101" depart="121.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_102" depart="122.40" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_103" depart="123.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_104" depart="124.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_105" depart="126.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_106" depart="127.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_107" depart="128.40" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_108" depart="129.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_109" depart="130.80" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_110" depart="132.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_111" depart="133.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_112" depart="134.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_113" depart="135.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_114" depart="136.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_115" depart="138.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_116" depart="139.20" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_117" depart="140.40" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_118" depart="141.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_119" depart="142.80" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_120" depart="144.00" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_121" depart="145.20" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_122" depart="146.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_123" depart="147.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_124" depart="148.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_125" depart="150.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_126" depart="151.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_127" depart="152.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_128" depart="153.60" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_129" depart="154.80" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_130" depart="156.00" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_131" depart="157.20" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_132" depart="158.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_133" depart="159.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_134" depart="160.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_135" depart="162.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_136" depart="163.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_137" depart="164.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_138" depart="165.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_139" depart="166.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_140" depart="168.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_141" depart="169.20" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_142" depart="170.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_143" depart="171.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_144" depart="172.80" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_145" depart="174.00" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_146" depart="175.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_147" depart="176.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_148" depart="177.60" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_149" depart="178.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_150" depart="180.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_151" depart="181.20" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_152" depart="182.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_153" depart="183.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_154" depart="184.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_155" depart="186.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_156" depart="187.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_157" depart="188.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_158" depart="189.60" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_159" depart="190.80" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_160" depart="192.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_161" depart="193.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_162" depart="194.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_163" depart="195.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_164" depart="196.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_165" depart="198.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_166" depart="199.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_167" depart="200.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_168" depart="201.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_169" depart="202.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_170" depart="204.00" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_171" depart="205.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_172" depart="206.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_173" depart="207.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_174" depart="208.80" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_175" depart="210.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_176" depart="211.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_177" depart="212.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_178" depart="213.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_179" depart="214.80" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_180" depart="216.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_181" depart="217.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_182" depart="218.40" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_183" depart="219.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_184" depart="220.80" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_185" depart="222.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_186" depart="223.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_187" depart="224.40" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_188" depart="225.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_189" depart="226.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_190" depart="228.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_191" depart="229.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_192" depart="230.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_193" depart="231.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_194" depart="232.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_195" depart="234.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_196" depart="235.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_197" depart="236.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_198" depart="237.60" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_199" depart="238.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_200" depart="240.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_201" depart="241.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_202" depart="242.40" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_203" depart="243.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_204" depart="244.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_205" depart="246.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_206" depart="247.20" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_207" depart="248.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_208" depart="249.60" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_209" depart="250.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_210" depart="252.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_211" depart="253.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_212" depart="254.40" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_213" depart="255.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_214" depart="256.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_215" depart="258.00" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_216" depart="259.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_217" depart="260.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_218" depart="261.60" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_219" depart="262.80" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_220" depart="264.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_221" depart="265.20" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_222" depart="266.40" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_223" depart="267.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_224" depart="268.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_225" depart="270.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_226" depart="271.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_227" depart="272.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_228" depart="273.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_229" depart="274.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_230" depart="276.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_231" depart="277.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_232" depart="278.40" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_233" depart="279.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_234" depart="280.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_235" depart="282.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_236" depart="283.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_237" depart="284.40" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_238" depart="285.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_239" depart="286.80" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_240" depart="288.00" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_241" depart="289.20" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_242" depart="290.40" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_243" depart="291.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_244" depart="292.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_245" depart="294.00" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_246" depart="295.20" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_247" depart="296.40" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_248" depart="297.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_249" depart="298.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_250" depart="300.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_251" depart="301.20" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_252" depart="302.40" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_253" depart="303.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_254" depart="304.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_255" depart="306.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_256" depart="307.20" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_257" depart="308.40" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_258" depart="309.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_259" depart="310.80" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_260" depart="312.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_261" depart="313.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_262" depart="314.40" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_263" depart="315.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_264" depart="316.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_265" depart="318.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_266" depart="319.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_267" depart="320.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_268" depart="321.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_269" depart="322.80" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_270" depart="324.00" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_271" depart="325.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_272" depart="326.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_273" depart="327.60" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_274" depart="328.80" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_275" depart="330.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_276" depart="331.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_277" depart="332.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_278" depart="333.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_279" depart="334.80" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5_280" depart="336.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_281" depart="337.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_282" depart="338.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_283" depart="339.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_284" depart="340.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_285" depart="342.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_286" depart="343.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_287" depart="344.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_288" depart="345.60" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_289" depart="346.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_290" depart="348.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_291" depart="349.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_292" depart="350.40" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_293" depart="351.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_294" depart="352.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_295" depart="354.00" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_296" depart="355.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_297" depart="356.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_298" depart="357.60" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_299" depart="358.80" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_300" depart="360.00" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_301" depart="361.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_302" depart="362.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_303" depart="363.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_304" depart="364.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_305" depart="366.00" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_306" depart="367.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_307" depart="368.40" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_308" depart="369.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_309" depart="370.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_310" depart="372.00" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_311" depart="373.20" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_312" depart="374.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_313" depart="375.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_314" depart="376.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_315" depart="378.00" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_316" depart="379.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_317" depart="380.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_318" depart="381.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_319" depart="382.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_320" depart="384.00" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_321" depart="385.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_322" depart="386.40" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_323" depart="387.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_324" depart="388.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_325" depart="390.00" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_326" depart="391.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_327" depart="392.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_328" depart="393.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_329" depart="394.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_330" depart="396.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_331" depart="397.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_332" depart="398.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_333" depart="399.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_334" depart="400.80" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_335" depart="402.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_336" depart="403.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_337" depart="404.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_338" depart="405.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_339" depart="406.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_340" depart="408.00" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5_341" depart="409.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_342" depart="410.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_343" depart="411.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_344" depart="412.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_345" depart="414.00" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_346" depart="415.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_347" depart="416.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_348" depart="417.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_349" depart="418.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_350" depart="420.00" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_351" depart="421.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_352" depart="422.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_353" depart="423.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_354" depart="424.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_355" depart="426.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_356" depart="427.20" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_357" depart="428.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_358" depart="429.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_359" depart="430.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_360" depart="432.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_361" depart="433.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_362" depart="434.40" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_363" depart="435.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_364" depart="436.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_365" depart="438.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_366" depart="439.20" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_367" depart="440.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_368" depart="441.60" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_369" depart="442.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_370" depart="444.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_371" depart="445.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_372" depart="446.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_373" depart="447.60" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_374" depart="448.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_375" depart="450.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_376" depart="451.20" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_377" depart="452.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_378" depart="453.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_379" depart="454.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_380" depart="456.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_381" depart="457.20" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_382" depart="458.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_383" depart="459.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_384" depart="460.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_385" depart="462.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_386" depart="463.20" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_387" depart="464.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_388" depart="465.60" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_389" depart="466.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_390" depart="468.00" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_391" depart="469.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_392" depart="470.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_393" depart="471.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_394" depart="472.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_395" depart="474.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_396" depart="475.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_397" depart="476.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_398" depart="477.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_399" depart="478.80" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_400" depart="480.00" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_401" depart="481.20" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_402" depart="482.40" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_403" depart="483.60" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_404" depart="484.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_405" depart="486.00" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5_406" depart="487.20" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_407" depart="488.40" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_408" depart="489.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_409" depart="490.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_410" depart="492.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_411" depart="493.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_412" depart="494.40" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_413" depart="495.60" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_414" depart="496.80" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_415" depart="498.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_416" depart="499.20" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_417" depart="500.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_418" depart="501.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_419" depart="502.80" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_420" depart="504.00" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_421" depart="505.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_422" depart="506.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_423" depart="507.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_424" depart="508.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_425" depart="510.00" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_426" depart="511.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_427" depart="512.40" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_428" depart="513.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_429" depart="514.80" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5_430" depart="516.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_431" depart="517.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_432" depart="518.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_433" depart="519.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_434" depart="520.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_435" depart="522.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_436" depart="523.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_437" depart="524.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_438" depart="525.60" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_439" depart="526.80" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_440" depart="528.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_441" depart="529.20" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_442" depart="530.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_443" depart="531.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_444" depart="532.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_445" depart="534.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_446" depart="535.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_447" depart="536.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_448" depart="537.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_449" depart="538.80" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_450" depart="540.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_451" depart="541.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_452" depart="542.40" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_453" depart="543.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_454" depart="544.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_455" depart="546.00" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_456" depart="547.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_457" depart="548.40" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_458" depart="549.60" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_459" depart="550.80" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_460" depart="552.00" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_461" depart="553.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_462" depart="554.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_463" depart="555.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_464" depart="556.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_465" depart="558.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_466" depart="559.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_467" depart="560.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_468" depart="561.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_469" depart="562.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_470" depart="564.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_471" depart="565.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_472" depart="566.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_473" depart="567.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_474" depart="568.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_475" depart="570.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_476" depart="571.20" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_477" depart="572.40" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_478" depart="573.60" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_479" depart="574.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_480" depart="576.00" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_481" depart="577.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_482" depart="578.40" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_483" depart="579.60" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_484" depart="580.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_485" depart="582.00" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_486" depart="583.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_487" depart="584.40" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_488" depart="585.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_489" depart="586.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_490" depart="588.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_491" depart="589.20" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_492" depart="590.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_493" depart="591.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_494" depart="592.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_495" depart="594.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_496" depart="595.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5_497" depart="596.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_498" depart="597.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_499" depart="598.80" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_500" depart="600.00" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_501" depart="601.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_502" depart="602.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_503" depart="603.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_504" depart="604.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_505" depart="606.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_506" depart="607.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_507" depart="608.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_508" depart="609.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_509" depart="610.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_510" depart="612.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_511" depart="613.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_512" depart="614.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_513" depart="615.60" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_514" depart="616.80" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_515" depart="618.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_516" depart="619.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_517" depart="620.40" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_518" depart="621.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_519" depart="622.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_520" depart="624.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_521" depart="625.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_522" depart="626.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_523" depart="627.60" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_524" depart="628.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_525" depart="630.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_526" depart="631.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_527" depart="632.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_528" depart="633.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_529" depart="634.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_530" depart="636.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_531" depart="637.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_532" depart="638.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_533" depart="639.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_534" depart="640.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_535" depart="642.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_536" depart="643.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_537" depart="644.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_538" depart="645.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_539" depart="646.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_540" depart="648.00" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_541" depart="649.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_542" depart="650.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_543" depart="651.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_544" depart="652.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_545" depart="654.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_546" depart="655.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_547" depart="656.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_548" depart="657.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_549" depart="658.80" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_550" depart="660.00" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_551" depart="661.20" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_552" depart="662.40" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_553" depart="663.60" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_554" depart="664.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_555" depart="666.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_556" depart="667.20" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_557" depart="668.40" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_558" depart="669.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_559" depart="670.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_560" depart="672.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_561" depart="673.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_562" depart="674.40" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_563" depart="675.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_564" depart="676.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_565" depart="678.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_566" depart="679.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_567" depart="680.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_568" depart="681.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_569" depart="682.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_570" depart="684.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_571" depart="685.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_572" depart="686.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_573" depart="687.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_574" depart="688.80" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_575" depart="690.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_576" depart="691.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_577" depart="692.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_578" depart="693.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_579" depart="694.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_580" depart="696.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_581" depart="697.20" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_582" depart="698.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_583" depart="699.60" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_584" depart="700.80" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_585" depart="702.00" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_586" depart="703.20" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_587" depart="704.40" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_588" depart="705.60" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_589" depart="706.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_590" depart="708.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_591" depart="709.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_592" depart="710.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_593" depart="711.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_594" depart="712.80" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_595" depart="714.00" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_596" depart="715.20" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_597" depart="716.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_598" depart="717.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_599" depart="718.80" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_600" depart="720.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_601" depart="721.20" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_602" depart="722.40" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_603" depart="723.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_604" depart="724.80" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_605" depart="726.00" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_606" depart="727.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_607" depart="728.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_608" depart="729.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_609" depart="730.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_610" depart="732.00" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_611" depart="733.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_612" depart="734.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_613" depart="735.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_614" depart="736.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_615" depart="738.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_616" depart="739.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_617" depart="740.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_618" depart="741.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_619" depart="742.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_620" depart="744.00" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_621" depart="745.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_622" depart="746.40" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_623" depart="747.60" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_624" depart="748.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_625" depart="750.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_626" depart="751.20" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_627" depart="752.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_628" depart="753.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_629" depart="754.80" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_630" depart="756.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_631" depart="757.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_632" depart="758.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_633" depart="759.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_634" depart="760.80" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_635" depart="762.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_636" depart="763.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_637" depart="764.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_638" depart="765.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_639" depart="766.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_640" depart="768.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_641" depart="769.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_642" depart="770.40" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_643" depart="771.60" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_644" depart="772.80" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_645" depart="774.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_646" depart="775.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_647" depart="776.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_648" depart="777.60" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_649" depart="778.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_650" depart="780.00" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_651" depart="781.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_652" depart="782.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_653" depart="783.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_654" depart="784.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_655" depart="786.00" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_656" depart="787.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_657" depart="788.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_658" depart="789.60" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_659" depart="790.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_660" depart="792.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_661" depart="793.20" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_662" depart="794.40" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_663" depart="795.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_664" depart="796.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_665" depart="798.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_666" depart="799.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_667" depart="800.40" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_668" depart="801.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_669" depart="802.80" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_670" depart="804.00" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_671" depart="805.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_672" depart="806.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_673" depart="807.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_674" depart="808.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_675" depart="810.00" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_676" depart="811.20" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_677" depart="812.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_678" depart="813.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_679" depart="814.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_680" depart="816.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_681" depart="817.20" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_682" depart="818.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_683" depart="819.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_684" depart="820.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_685" depart="822.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_686" depart="823.20" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_687" depart="824.40" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_688" depart="825.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5_689" depart="826.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_690" depart="828.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_691" depart="829.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_692" depart="830.40" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_693" depart="831.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_694" depart="832.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_695" depart="834.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_696" depart="835.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_697" depart="836.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_698" depart="837.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_699" depart="838.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_700" depart="840.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_701" depart="841.20" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_702" depart="842.40" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_703" depart="843.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_704" depart="844.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_705" depart="846.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_706" depart="847.20" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_707" depart="848.40" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_708" depart="849.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_709" depart="850.80" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_710" depart="852.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_711" depart="853.20" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_712" depart="854.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_713" depart="855.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_714" depart="856.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_715" depart="858.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_716" depart="859.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_717" depart="860.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_718" depart="861.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_719" depart="862.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_720" depart="864.00" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_721" depart="865.20" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_722" depart="866.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_723" depart="867.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_724" depart="868.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_725" depart="870.00" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_726" depart="871.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_727" depart="872.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_728" depart="873.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_729" depart="874.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_730" depart="876.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_731" depart="877.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_732" depart="878.40" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_733" depart="879.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_734" depart="880.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_735" depart="882.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_736" depart="883.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_737" depart="884.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_738" depart="885.60" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_739" depart="886.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_740" depart="888.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_741" depart="889.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_742" depart="890.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_743" depart="891.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_744" depart="892.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_745" depart="894.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_746" depart="895.20" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_747" depart="896.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_748" depart="897.60" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_749" depart="898.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_750" depart="900.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_751" depart="901.20" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_752" depart="902.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_753" depart="903.60" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_754" depart="904.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_755" depart="906.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_756" depart="907.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_757" depart="908.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_758" depart="909.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_759" depart="910.80" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_760" depart="912.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_761" depart="913.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_762" depart="914.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_763" depart="915.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_764" depart="916.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_765" depart="918.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_766" depart="919.20" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_767" depart="920.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_768" depart="921.60" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_769" depart="922.80" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_770" depart="924.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_771" depart="925.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_772" depart="926.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_773" depart="927.60" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_774" depart="928.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_775" depart="930.00" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_776" depart="931.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_777" depart="932.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_778" depart="933.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_779" depart="934.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_780" depart="936.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_781" depart="937.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_782" depart="938.40" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_783" depart="939.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_784" depart="940.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_785" depart="942.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_786" depart="943.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_787" depart="944.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_788" depart="945.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_789" depart="946.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_790" depart="948.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_791" depart="949.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_792" depart="950.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_793" depart="951.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_794" depart="952.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_795" depart="954.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_796" depart="955.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_797" depart="956.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_798" depart="957.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_799" depart="958.80" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_800" depart="960.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_801" depart="961.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_802" depart="962.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_803" depart="963.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_804" depart="964.80" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_805" depart="966.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_806" depart="967.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_807" depart="968.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_808" depart="969.60" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_809" depart="970.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_810" depart="972.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_811" depart="973.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_812" depart="974.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_813" depart="975.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_814" depart="976.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_815" depart="978.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_816" depart="979.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_817" depart="980.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_818" depart="981.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_819" depart="982.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_820" depart="984.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_821" depart="985.20" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_822" depart="986.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_823" depart="987.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_824" depart="988.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_825" depart="990.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_826" depart="991.20" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_827" depart="992.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_828" depart="993.60" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_829" depart="994.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_830" depart="996.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_831" depart="997.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_832" depart="998.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_833" depart="999.60" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_834" depart="1000.80" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_835" depart="1002.00" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_836" depart="1003.20" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_837" depart="1004.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_838" depart="1005.60" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_839" depart="1006.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_840" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_841" depart="1009.20" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_842" depart="1010.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_843" depart="1011.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_844" depart="1012.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_845" depart="1014.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_846" depart="1015.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_847" depart="1016.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_848" depart="1017.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_849" depart="1018.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_850" depart="1020.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_851" depart="1021.20" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_852" depart="1022.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_853" depart="1023.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_854" depart="1024.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_855" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_856" depart="1027.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_857" depart="1028.40" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_858" depart="1029.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_859" depart="1030.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_860" depart="1032.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_861" depart="1033.20" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_862" depart="1034.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_863" depart="1035.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_864" depart="1036.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_865" depart="1038.00" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_866" depart="1039.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_867" depart="1040.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_868" depart="1041.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_869" depart="1042.80" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_870" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_871" depart="1045.20" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_872" depart="1046.40" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_873" depart="1047.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_874" depart="1048.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_875" depart="1050.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_876" depart="1051.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_877" depart="1052.40" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_878" depart="1053.60" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_879" depart="1054.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_880" depart="1056.00" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_881" depart="1057.20" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_882" depart="1058.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_883" depart="1059.60" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_884" depart="1060.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_885" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_886" depart="1063.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_887" depart="1064.40" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_888" depart="1065.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_889" depart="1066.80" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_890" depart="1068.00" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_891" depart="1069.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_892" depart="1070.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_893" depart="1071.60" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_894" depart="1072.80" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_895" depart="1074.00" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_896" depart="1075.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_897" depart="1076.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_898" depart="1077.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_899" depart="1078.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_900" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_901" depart="1081.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_902" depart="1082.40" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_903" depart="1083.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_904" depart="1084.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_905" depart="1086.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_906" depart="1087.20" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_907" depart="1088.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_908" depart="1089.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_909" depart="1090.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_910" depart="1092.00" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_911" depart="1093.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_912" depart="1094.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_913" depart="1095.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_914" depart="1096.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_915" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_916" depart="1099.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_917" depart="1100.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_918" depart="1101.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_919" depart="1102.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_920" depart="1104.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_921" depart="1105.20" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_922" depart="1106.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_923" depart="1107.60" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_924" depart="1108.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_925" depart="1110.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_926" depart="1111.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_927" depart="1112.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_928" depart="1113.60" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_929" depart="1114.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_930" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_931" depart="1117.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_932" depart="1118.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_933" depart="1119.60" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_934" depart="1120.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_935" depart="1122.00" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_936" depart="1123.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_937" depart="1124.40" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_938" depart="1125.60" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_939" depart="1126.80" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_940" depart="1128.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_941" depart="1129.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_942" depart="1130.40" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_943" depart="1131.60" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_944" depart="1132.80" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_945" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_946" depart="1135.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_947" depart="1136.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_948" depart="1137.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_949" depart="1138.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_950" depart="1140.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_951" depart="1141.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_952" depart="1142.40" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_953" depart="1143.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_954" depart="1144.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_955" depart="1146.00" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_956" depart="1147.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_957" depart="1148.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_958" depart="1149.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_959" depart="1150.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_960" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_961" depart="1153.20" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_962" depart="1154.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_963" depart="1155.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_964" depart="1156.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_965" depart="1158.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_966" depart="1159.20" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_967" depart="1160.40" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_968" depart="1161.60" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_969" depart="1162.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_970" depart="1164.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_971" depart="1165.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_972" depart="1166.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_973" depart="1167.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_974" depart="1168.80" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_975" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_976" depart="1171.20" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_977" depart="1172.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_978" depart="1173.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_979" depart="1174.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_980" depart="1176.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_981" depart="1177.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_982" depart="1178.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_983" depart="1179.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_984" depart="1180.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_985" depart="1182.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_986" depart="1183.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_987" depart="1184.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_988" depart="1185.60" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_989" depart="1186.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_990" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_991" depart="1189.20" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_992" depart="1190.40" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_993" depart="1191.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_994" depart="1192.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_995" depart="1194.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_996" depart="1195.20" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_997" depart="1196.40" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_998" depart="1197.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_999" depart="1198.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_1000" depart="1200.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1001" depart="1201.20" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1002" depart="1202.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1003" depart="1203.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1004" depart="1204.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1005" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1006" depart="1207.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1007" depart="1208.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1008" depart="1209.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_1009" depart="1210.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_1010" depart="1212.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1011" depart="1213.20" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1012" depart="1214.40" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1013" depart="1215.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1014" depart="1216.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_1015" depart="1218.00" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1016" depart="1219.20" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1017" depart="1220.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1018" depart="1221.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1019" depart="1222.80" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1020" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_1021" depart="1225.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1022" depart="1226.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1023" depart="1227.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1024" depart="1228.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1025" depart="1230.00" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1026" depart="1231.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1027" depart="1232.40" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1028" depart="1233.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1029" depart="1234.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1030" depart="1236.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1031" depart="1237.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1032" depart="1238.40" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1033" depart="1239.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1034" depart="1240.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1035" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1036" depart="1243.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1037" depart="1244.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1038" depart="1245.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1039" depart="1246.80" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_1040" depart="1248.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1041" depart="1249.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1042" depart="1250.40" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1043" depart="1251.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1044" depart="1252.80" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1045" depart="1254.00" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1046" depart="1255.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1047" depart="1256.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1048" depart="1257.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1049" depart="1258.80" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1050" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1051" depart="1261.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1052" depart="1262.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1053" depart="1263.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1054" depart="1264.80" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_1055" depart="1266.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1056" depart="1267.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1057" depart="1268.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5_1058" depart="1269.60" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1059" depart="1270.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1060" depart="1272.00" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_1061" depart="1273.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1062" depart="1274.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_1063" depart="1275.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_1064" depart="1276.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_1065" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1066" depart="1279.20" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_1067" depart="1280.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1068" depart="1281.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1069" depart="1282.80" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1070" depart="1284.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1071" depart="1285.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_1072" depart="1286.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1073" depart="1287.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1074" depart="1288.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1075" depart="1290.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1076" depart="1291.20" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1077" depart="1292.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5_1078" depart="1293.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1079" depart="1294.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1080" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1081" depart="1297.20" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1082" depart="1298.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_1083" depart="1299.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1084" depart="1300.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1085" depart="1302.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_1086" depart="1303.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1087" depart="1304.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_1088" depart="1305.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1089" depart="1306.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1090" depart="1308.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1091" depart="1309.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1092" depart="1310.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1093" depart="1311.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1094" depart="1312.80" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1095" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1096" depart="1315.20" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1097" depart="1316.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1098" depart="1317.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1099" depart="1318.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1100" depart="1320.00" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1101" depart="1321.20" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_1102" depart="1322.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1103" depart="1323.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1104" depart="1324.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1105" depart="1326.00" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1106" depart="1327.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1107" depart="1328.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1108" depart="1329.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1109" depart="1330.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_1110" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1111" depart="1333.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1112" depart="1334.40" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5_1113" depart="1335.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1114" depart="1336.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1115" depart="1338.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1116" depart="1339.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1117" depart="1340.40" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1118" depart="1341.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1119" depart="1342.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_1120" depart="1344.00" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1121" depart="1345.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1122" depart="1346.40" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1123" depart="1347.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_1124" depart="1348.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1125" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1126" depart="1351.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_1127" depart="1352.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_1128" depart="1353.60" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_1129" depart="1354.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1130" depart="1356.00" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_1131" depart="1357.20" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1132" depart="1358.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1133" depart="1359.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1134" depart="1360.80" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1135" depart="1362.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_1136" depart="1363.20" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_1137" depart="1364.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1138" depart="1365.60" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1139" depart="1366.80" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1140" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1141" depart="1369.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_1142" depart="1370.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1143" depart="1371.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1144" depart="1372.80" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1145" depart="1374.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1146" depart="1375.20" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1147" depart="1376.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1148" depart="1377.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1149" depart="1378.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1150" depart="1380.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1151" depart="1381.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1152" depart="1382.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1153" depart="1383.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1154" depart="1384.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1155" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1156" depart="1387.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_1157" depart="1388.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1158" depart="1389.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1159" depart="1390.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1160" depart="1392.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_1161" depart="1393.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1162" depart="1394.40" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1163" depart="1395.60" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1164" depart="1396.80" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_1165" depart="1398.00" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1166" depart="1399.20" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1167" depart="1400.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1168" depart="1401.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1169" depart="1402.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1170" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1171" depart="1405.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1172" depart="1406.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1173" depart="1407.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1174" depart="1408.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1175" depart="1410.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1176" depart="1411.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1177" depart="1412.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1178" depart="1413.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1179" depart="1414.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_1180" depart="1416.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1181" depart="1417.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1182" depart="1418.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_1183" depart="1419.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1184" depart="1420.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1185" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1186" depart="1423.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1187" depart="1424.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1188" depart="1425.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1189" depart="1426.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1190" depart="1428.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1191" depart="1429.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1192" depart="1430.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1193" depart="1431.60" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_1194" depart="1432.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1195" depart="1434.00" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_1196" depart="1435.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_1197" depart="1436.40" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1198" depart="1437.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1199" depart="1438.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1200" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1201" depart="1441.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5_1202" depart="1442.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1203" depart="1443.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1204" depart="1444.80" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1205" depart="1446.00" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1206" depart="1447.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_1207" depart="1448.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1208" depart="1449.60" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1209" depart="1450.80" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1210" depart="1452.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1211" depart="1453.20" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1212" depart="1454.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1213" depart="1455.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1214" depart="1456.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1215" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1216" depart="1459.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1217" depart="1460.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1218" depart="1461.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1219" depart="1462.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1220" depart="1464.00" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1221" depart="1465.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1222" depart="1466.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_1223" depart="1467.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1224" depart="1468.80" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1225" depart="1470.00" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1226" depart="1471.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1227" depart="1472.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1228" depart="1473.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1229" depart="1474.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1230" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1231" depart="1477.20" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1232" depart="1478.40" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1233" depart="1479.60" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_1234" depart="1480.80" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1235" depart="1482.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1236" depart="1483.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1237" depart="1484.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1238" depart="1485.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1239" depart="1486.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1240" depart="1488.00" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1241" depart="1489.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1242" depart="1490.40" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1243" depart="1491.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1244" depart="1492.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1245" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1246" depart="1495.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1247" depart="1496.40" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1248" depart="1497.60" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1249" depart="1498.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1250" depart="1500.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1251" depart="1501.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1252" depart="1502.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1253" depart="1503.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1254" depart="1504.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1255" depart="1506.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_1256" depart="1507.20" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1257" depart="1508.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1258" depart="1509.60" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1259" depart="1510.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1260" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1261" depart="1513.20" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1262" depart="1514.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1263" depart="1515.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1264" depart="1516.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1265" depart="1518.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1266" depart="1519.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1267" depart="1520.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1268" depart="1521.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1269" depart="1522.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1270" depart="1524.00" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1271" depart="1525.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1272" depart="1526.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1273" depart="1527.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_1274" depart="1528.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1275" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1276" depart="1531.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1277" depart="1532.40" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1278" depart="1533.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_1279" depart="1534.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1280" depart="1536.00" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1281" depart="1537.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1282" depart="1538.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1283" depart="1539.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1284" depart="1540.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1285" depart="1542.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1286" depart="1543.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_1287" depart="1544.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1288" depart="1545.60" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_1289" depart="1546.80" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5_1290" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1291" depart="1549.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1292" depart="1550.40" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1293" depart="1551.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_1294" depart="1552.80" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1295" depart="1554.00" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1296" depart="1555.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1297" depart="1556.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_1298" depart="1557.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1299" depart="1558.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1300" depart="1560.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1301" depart="1561.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1302" depart="1562.40" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1303" depart="1563.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1304" depart="1564.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1305" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1306" depart="1567.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1307" depart="1568.40" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1308" depart="1569.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1309" depart="1570.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1310" depart="1572.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1311" depart="1573.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1312" depart="1574.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1313" depart="1575.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1314" depart="1576.80" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1315" depart="1578.00" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1316" depart="1579.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1317" depart="1580.40" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1318" depart="1581.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1319" depart="1582.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1320" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1321" depart="1585.20" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1322" depart="1586.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1323" depart="1587.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1324" depart="1588.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_1325" depart="1590.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1326" depart="1591.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1327" depart="1592.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1328" depart="1593.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1329" depart="1594.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1330" depart="1596.00" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1331" depart="1597.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_1332" depart="1598.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1333" depart="1599.60" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1334" depart="1600.80" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1335" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_1336" depart="1603.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1337" depart="1604.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1338" depart="1605.60" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1339" depart="1606.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1340" depart="1608.00" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1341" depart="1609.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1342" depart="1610.40" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1343" depart="1611.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1344" depart="1612.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1345" depart="1614.00" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1346" depart="1615.20" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1347" depart="1616.40" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1348" depart="1617.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1349" depart="1618.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_1350" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1351" depart="1621.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1352" depart="1622.40" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1353" depart="1623.60" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1354" depart="1624.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_1355" depart="1626.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1356" depart="1627.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1357" depart="1628.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1358" depart="1629.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1359" depart="1630.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1360" depart="1632.00" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_1361" depart="1633.20" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1362" depart="1634.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1363" depart="1635.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1364" depart="1636.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_1365" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1366" depart="1639.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1367" depart="1640.40" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1368" depart="1641.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1369" depart="1642.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1370" depart="1644.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1371" depart="1645.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1372" depart="1646.40" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1373" depart="1647.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_1374" depart="1648.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1375" depart="1650.00" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1376" depart="1651.20" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1377" depart="1652.40" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1378" depart="1653.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1379" depart="1654.80" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1380" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1381" depart="1657.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1382" depart="1658.40" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1383" depart="1659.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1384" depart="1660.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1385" depart="1662.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1386" depart="1663.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1387" depart="1664.40" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1388" depart="1665.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1389" depart="1666.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1390" depart="1668.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1391" depart="1669.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1392" depart="1670.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1393" depart="1671.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1394" depart="1672.80" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1395" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1396" depart="1675.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1397" depart="1676.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1398" depart="1677.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1399" depart="1678.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1400" depart="1680.00" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1401" depart="1681.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1402" depart="1682.40" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1403" depart="1683.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1404" depart="1684.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1405" depart="1686.00" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1406" depart="1687.20" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1407" depart="1688.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1408" depart="1689.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_1409" depart="1690.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1410" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_1411" depart="1693.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1412" depart="1694.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1413" depart="1695.60" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1414" depart="1696.80" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_1415" depart="1698.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1416" depart="1699.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1417" depart="1700.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1418" depart="1701.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_1419" depart="1702.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_1420" depart="1704.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1421" depart="1705.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1422" depart="1706.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1423" depart="1707.60" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1424" depart="1708.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1425" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1426" depart="1711.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1427" depart="1712.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1428" depart="1713.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1429" depart="1714.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1430" depart="1716.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1431" depart="1717.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1432" depart="1718.40" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1433" depart="1719.60" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1434" depart="1720.80" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1435" depart="1722.00" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1436" depart="1723.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1437" depart="1724.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1438" depart="1725.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1439" depart="1726.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1440" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_1441" depart="1729.20" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1442" depart="1730.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1443" depart="1731.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1444" depart="1732.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1445" depart="1734.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1446" depart="1735.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1447" depart="1736.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1448" depart="1737.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1449" depart="1738.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1450" depart="1740.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1451" depart="1741.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1452" depart="1742.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1453" depart="1743.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1454" depart="1744.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1455" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1456" depart="1747.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1457" depart="1748.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1458" depart="1749.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1459" depart="1750.80" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1460" depart="1752.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1461" depart="1753.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1462" depart="1754.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1463" depart="1755.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5_1464" depart="1756.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1465" depart="1758.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1466" depart="1759.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1467" depart="1760.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1468" depart="1761.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_1469" depart="1762.80" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1470" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1471" depart="1765.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1472" depart="1766.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1473" depart="1767.60" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1474" depart="1768.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1475" depart="1770.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1476" depart="1771.20" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1477" depart="1772.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1478" depart="1773.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1479" depart="1774.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_1480" depart="1776.00" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1481" depart="1777.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1482" depart="1778.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1483" depart="1779.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1484" depart="1780.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1485" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_1486" depart="1783.20" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1487" depart="1784.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1488" depart="1785.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1489" depart="1786.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1490" depart="1788.00" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_1491" depart="1789.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1492" depart="1790.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1493" depart="1791.60" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1494" depart="1792.80" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1495" depart="1794.00" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1496" depart="1795.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_1497" depart="1796.40" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1498" depart="1797.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1499" depart="1798.80" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1500" depart="1800.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1501" depart="1801.20" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1502" depart="1802.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_1503" depart="1803.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1504" depart="1804.80" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1505" depart="1806.00" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1506" depart="1807.20" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1507" depart="1808.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_1508" depart="1809.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1509" depart="1810.80" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1510" depart="1812.00" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1511" depart="1813.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1512" depart="1814.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_1513" depart="1815.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_1514" depart="1816.80" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_1515" depart="1818.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1516" depart="1819.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_1517" depart="1820.40" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1518" depart="1821.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1519" depart="1822.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1520" depart="1824.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1521" depart="1825.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1522" depart="1826.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_1523" depart="1827.60" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1524" depart="1828.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1525" depart="1830.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1526" depart="1831.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1527" depart="1832.40" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1528" depart="1833.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_1529" depart="1834.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1530" depart="1836.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1531" depart="1837.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1532" depart="1838.40" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1533" depart="1839.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1534" depart="1840.80" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_1535" depart="1842.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1536" depart="1843.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1537" depart="1844.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1538" depart="1845.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1539" depart="1846.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1540" depart="1848.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1541" depart="1849.20" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1542" depart="1850.40" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1543" depart="1851.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1544" depart="1852.80" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1545" depart="1854.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1546" depart="1855.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1547" depart="1856.40" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_1548" depart="1857.60" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1549" depart="1858.80" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1550" depart="1860.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1551" depart="1861.20" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1552" depart="1862.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1553" depart="1863.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1554" depart="1864.80" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1555" depart="1866.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1556" depart="1867.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1557" depart="1868.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1558" depart="1869.60" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1559" depart="1870.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1560" depart="1872.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1561" depart="1873.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1562" depart="1874.40" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1563" depart="1875.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1564" depart="1876.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1565" depart="1878.00" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_1566" depart="1879.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5_1567" depart="1880.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1568" depart="1881.60" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1569" depart="1882.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1570" depart="1884.00" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1571" depart="1885.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1572" depart="1886.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1573" depart="1887.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_1574" depart="1888.80" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1575" depart="1890.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1576" depart="1891.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1577" depart="1892.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1578" depart="1893.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1579" depart="1894.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1580" depart="1896.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1581" depart="1897.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1582" depart="1898.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1583" depart="1899.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1584" depart="1900.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1585" depart="1902.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1586" depart="1903.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1587" depart="1904.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1588" depart="1905.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1589" depart="1906.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1590" depart="1908.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1591" depart="1909.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1592" depart="1910.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1593" depart="1911.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_1594" depart="1912.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_1595" depart="1914.00" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1596" depart="1915.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1597" depart="1916.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1598" depart="1917.60" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1599" depart="1918.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1600" depart="1920.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1601" depart="1921.20" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1602" depart="1922.40" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1603" depart="1923.60" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1604" depart="1924.80" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1605" depart="1926.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1606" depart="1927.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1607" depart="1928.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1608" depart="1929.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1609" depart="1930.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1610" depart="1932.00" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1611" depart="1933.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_1612" depart="1934.40" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1613" depart="1935.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1614" depart="1936.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_1615" depart="1938.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1616" depart="1939.20" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1617" depart="1940.40" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1618" depart="1941.60" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1619" depart="1942.80" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1620" depart="1944.00" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1621" depart="1945.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1622" depart="1946.40" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1623" depart="1947.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1624" depart="1948.80" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1625" depart="1950.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1626" depart="1951.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1627" depart="1952.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1628" depart="1953.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1629" depart="1954.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1630" depart="1956.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1631" depart="1957.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1632" depart="1958.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1633" depart="1959.60" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1634" depart="1960.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1635" depart="1962.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1636" depart="1963.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1637" depart="1964.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1638" depart="1965.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1639" depart="1966.80" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_1640" depart="1968.00" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1641" depart="1969.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1642" depart="1970.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1643" depart="1971.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1644" depart="1972.80" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1645" depart="1974.00" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1646" depart="1975.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1647" depart="1976.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1648" depart="1977.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1649" depart="1978.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1650" depart="1980.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1651" depart="1981.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1652" depart="1982.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1653" depart="1983.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1654" depart="1984.80" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1655" depart="1986.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1656" depart="1987.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1657" depart="1988.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_1658" depart="1989.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1659" depart="1990.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_1660" depart="1992.00" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1661" depart="1993.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_1662" depart="1994.40" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1663" depart="1995.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_1664" depart="1996.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1665" depart="1998.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1666" depart="1999.20" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1667" depart="2000.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1668" depart="2001.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1669" depart="2002.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1670" depart="2004.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1671" depart="2005.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1672" depart="2006.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1673" depart="2007.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1674" depart="2008.80" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1675" depart="2010.00" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1676" depart="2011.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1677" depart="2012.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1678" depart="2013.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1679" depart="2014.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1680" depart="2016.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1681" depart="2017.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1682" depart="2018.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1683" depart="2019.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1684" depart="2020.80" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1685" depart="2022.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1686" depart="2023.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1687" depart="2024.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1688" depart="2025.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1689" depart="2026.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1690" depart="2028.00" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1691" depart="2029.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1692" depart="2030.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1693" depart="2031.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1694" depart="2032.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1695" depart="2034.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1696" depart="2035.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1697" depart="2036.40" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1698" depart="2037.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1699" depart="2038.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1700" depart="2040.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1701" depart="2041.20" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1702" depart="2042.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1703" depart="2043.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1704" depart="2044.80" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1705" depart="2046.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1706" depart="2047.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_1707" depart="2048.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1708" depart="2049.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1709" depart="2050.80" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1710" depart="2052.00" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1711" depart="2053.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1712" depart="2054.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1713" depart="2055.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1714" depart="2056.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1715" depart="2058.00" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5_1716" depart="2059.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1717" depart="2060.40" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1718" depart="2061.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1719" depart="2062.80" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1720" depart="2064.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1721" depart="2065.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_1722" depart="2066.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1723" depart="2067.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1724" depart="2068.80" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1725" depart="2070.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_1726" depart="2071.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1727" depart="2072.40" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1728" depart="2073.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1729" depart="2074.80" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1730" depart="2076.00" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_1731" depart="2077.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1732" depart="2078.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1733" depart="2079.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1734" depart="2080.80" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1735" depart="2082.00" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1736" depart="2083.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1737" depart="2084.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_1738" depart="2085.60" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1739" depart="2086.80" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1740" depart="2088.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_1741" depart="2089.20" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1742" depart="2090.40" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1743" depart="2091.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1744" depart="2092.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1745" depart="2094.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1746" depart="2095.20" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1747" depart="2096.40" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1748" depart="2097.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1749" depart="2098.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_1750" depart="2100.00" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1751" depart="2101.20" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1752" depart="2102.40" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1753" depart="2103.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1754" depart="2104.80" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1755" depart="2106.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1756" depart="2107.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1757" depart="2108.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1758" depart="2109.60" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1759" depart="2110.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1760" depart="2112.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1761" depart="2113.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1762" depart="2114.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1763" depart="2115.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1764" depart="2116.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1765" depart="2118.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1766" depart="2119.20" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1767" depart="2120.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1768" depart="2121.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1769" depart="2122.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1770" depart="2124.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1771" depart="2125.20" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_1772" depart="2126.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1773" depart="2127.60" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1774" depart="2128.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1775" depart="2130.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1776" depart="2131.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1777" depart="2132.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1778" depart="2133.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1779" depart="2134.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1780" depart="2136.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1781" depart="2137.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1782" depart="2138.40" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1783" depart="2139.60" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1784" depart="2140.80" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1785" depart="2142.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1786" depart="2143.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1787" depart="2144.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1788" depart="2145.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1789" depart="2146.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1790" depart="2148.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1791" depart="2149.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1792" depart="2150.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1793" depart="2151.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_1794" depart="2152.80" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1795" depart="2154.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1796" depart="2155.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_1797" depart="2156.40" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1798" depart="2157.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1799" depart="2158.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1800" depart="2160.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1801" depart="2161.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1802" depart="2162.40" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1803" depart="2163.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1804" depart="2164.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1805" depart="2166.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1806" depart="2167.20" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1807" depart="2168.40" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1808" depart="2169.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1809" depart="2170.80" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1810" depart="2172.00" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1811" depart="2173.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1812" depart="2174.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_1813" depart="2175.60" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1814" depart="2176.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1815" depart="2178.00" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1816" depart="2179.20" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_1817" depart="2180.40" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1818" depart="2181.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1819" depart="2182.80" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1820" depart="2184.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_1821" depart="2185.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_1822" depart="2186.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1823" depart="2187.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1824" depart="2188.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1825" depart="2190.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1826" depart="2191.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1827" depart="2192.40" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1828" depart="2193.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1829" depart="2194.80" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5_1830" depart="2196.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1831" depart="2197.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1832" depart="2198.40" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_1833" depart="2199.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1834" depart="2200.80" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1835" depart="2202.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1836" depart="2203.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1837" depart="2204.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1838" depart="2205.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1839" depart="2206.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_1840" depart="2208.00" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1841" depart="2209.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1842" depart="2210.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1843" depart="2211.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1844" depart="2212.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1845" depart="2214.00" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1846" depart="2215.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1847" depart="2216.40" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1848" depart="2217.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1849" depart="2218.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_1850" depart="2220.00" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1851" depart="2221.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1852" depart="2222.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1853" depart="2223.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1854" depart="2224.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1855" depart="2226.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1856" depart="2227.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1857" depart="2228.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1858" depart="2229.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1859" depart="2230.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1860" depart="2232.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1861" depart="2233.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1862" depart="2234.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1863" depart="2235.60" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1864" depart="2236.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1865" depart="2238.00" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1866" depart="2239.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1867" depart="2240.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_1868" depart="2241.60" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1869" depart="2242.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1870" depart="2244.00" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1871" depart="2245.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_1872" depart="2246.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1873" depart="2247.60" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1874" depart="2248.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_1875" depart="2250.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1876" depart="2251.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1877" depart="2252.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1878" depart="2253.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1879" depart="2254.80" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1880" depart="2256.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1881" depart="2257.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1882" depart="2258.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1883" depart="2259.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_1884" depart="2260.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1885" depart="2262.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1886" depart="2263.20" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1887" depart="2264.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1888" depart="2265.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1889" depart="2266.80" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1890" depart="2268.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1891" depart="2269.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_1892" depart="2270.40" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1893" depart="2271.60" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1894" depart="2272.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1895" depart="2274.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1896" depart="2275.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1897" depart="2276.40" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1898" depart="2277.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1899" depart="2278.80" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1900" depart="2280.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1901" depart="2281.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1902" depart="2282.40" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1903" depart="2283.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1904" depart="2284.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1905" depart="2286.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1906" depart="2287.20" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1907" depart="2288.40" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1908" depart="2289.60" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1909" depart="2290.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1910" depart="2292.00" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1911" depart="2293.20" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_1912" depart="2294.40" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1913" depart="2295.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1914" depart="2296.80" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1915" depart="2298.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1916" depart="2299.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1917" depart="2300.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_1918" depart="2301.60" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_1919" depart="2302.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_1920" depart="2304.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1921" depart="2305.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1922" depart="2306.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1923" depart="2307.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1924" depart="2308.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1925" depart="2310.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1926" depart="2311.20" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_1927" depart="2312.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1928" depart="2313.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1929" depart="2314.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1930" depart="2316.00" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1931" depart="2317.20" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1932" depart="2318.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1933" depart="2319.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1934" depart="2320.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1935" depart="2322.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_1936" depart="2323.20" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1937" depart="2324.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1938" depart="2325.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1939" depart="2326.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1940" depart="2328.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1941" depart="2329.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_1942" depart="2330.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1943" depart="2331.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1944" depart="2332.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1945" depart="2334.00" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1946" depart="2335.20" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1947" depart="2336.40" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1948" depart="2337.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1949" depart="2338.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1950" depart="2340.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1951" depart="2341.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1952" depart="2342.40" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_1953" depart="2343.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1954" depart="2344.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1955" depart="2346.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_1956" depart="2347.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1957" depart="2348.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1958" depart="2349.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1959" depart="2350.80" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_1960" depart="2352.00" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1961" depart="2353.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1962" depart="2354.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1963" depart="2355.60" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1964" depart="2356.80" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1965" depart="2358.00" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_1966" depart="2359.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_1967" depart="2360.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1968" depart="2361.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1969" depart="2362.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1970" depart="2364.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1971" depart="2365.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1972" depart="2366.40" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_1973" depart="2367.60" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1974" depart="2368.80" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1975" depart="2370.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1976" depart="2371.20" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_1977" depart="2372.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1978" depart="2373.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_1979" depart="2374.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_1980" depart="2376.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1981" depart="2377.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_1982" depart="2378.40" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_1983" depart="2379.60" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_1984" depart="2380.80" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1985" depart="2382.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_1986" depart="2383.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_1987" depart="2384.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1988" depart="2385.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1989" depart="2386.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_1990" depart="2388.00" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1991" depart="2389.20" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1992" depart="2390.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_1993" depart="2391.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_1994" depart="2392.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1995" depart="2394.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1996" depart="2395.20" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_1997" depart="2396.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_1998" depart="2397.60" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_1999" depart="2398.80" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2000" depart="2400.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_2001" depart="2401.20" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2002" depart="2402.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2003" depart="2403.60" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_2004" depart="2404.80" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2005" depart="2406.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_2006" depart="2407.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2007" depart="2408.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2008" depart="2409.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2009" depart="2410.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2010" depart="2412.00" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2011" depart="2413.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_2012" depart="2414.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_2013" depart="2415.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2014" depart="2416.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_2015" depart="2418.00" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2016" depart="2419.20" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2017" depart="2420.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2018" depart="2421.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2019" depart="2422.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2020" depart="2424.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2021" depart="2425.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2022" depart="2426.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2023" depart="2427.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2024" depart="2428.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_2025" depart="2430.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_2026" depart="2431.20" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2027" depart="2432.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2028" depart="2433.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2029" depart="2434.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2030" depart="2436.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2031" depart="2437.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2032" depart="2438.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2033" depart="2439.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2034" depart="2440.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2035" depart="2442.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2036" depart="2443.20" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2037" depart="2444.40" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2038" depart="2445.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_2039" depart="2446.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2040" depart="2448.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2041" depart="2449.20" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_2042" depart="2450.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2043" depart="2451.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2044" depart="2452.80" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2045" depart="2454.00" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2046" depart="2455.20" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2047" depart="2456.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2048" depart="2457.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2049" depart="2458.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2050" depart="2460.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_2051" depart="2461.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_2052" depart="2462.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2053" depart="2463.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2054" depart="2464.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_2055" depart="2466.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2056" depart="2467.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_2057" depart="2468.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2058" depart="2469.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_2059" depart="2470.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2060" depart="2472.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2061" depart="2473.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2062" depart="2474.40" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2063" depart="2475.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2064" depart="2476.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2065" depart="2478.00" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2066" depart="2479.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2067" depart="2480.40" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2068" depart="2481.60" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2069" depart="2482.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2070" depart="2484.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2071" depart="2485.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2072" depart="2486.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2073" depart="2487.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2074" depart="2488.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2075" depart="2490.00" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5_2076" depart="2491.20" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2077" depart="2492.40" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2078" depart="2493.60" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2079" depart="2494.80" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2080" depart="2496.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2081" depart="2497.20" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_2082" depart="2498.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_2083" depart="2499.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2084" depart="2500.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2085" depart="2502.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2086" depart="2503.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2087" depart="2504.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2088" depart="2505.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2089" depart="2506.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2090" depart="2508.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2091" depart="2509.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2092" depart="2510.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2093" depart="2511.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2094" depart="2512.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2095" depart="2514.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2096" depart="2515.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2097" depart="2516.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2098" depart="2517.60" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2099" depart="2518.80" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2100" depart="2520.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2101" depart="2521.20" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2102" depart="2522.40" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2103" depart="2523.60" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2104" depart="2524.80" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2105" depart="2526.00" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2106" depart="2527.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2107" depart="2528.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2108" depart="2529.60" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_2109" depart="2530.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2110" depart="2532.00" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2111" depart="2533.20" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_2112" depart="2534.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2113" depart="2535.60" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2114" depart="2536.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2115" depart="2538.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_2116" depart="2539.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2117" depart="2540.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2118" depart="2541.60" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2119" depart="2542.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2120" depart="2544.00" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2121" depart="2545.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2122" depart="2546.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2123" depart="2547.60" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2124" depart="2548.80" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_2125" depart="2550.00" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_2126" depart="2551.20" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2127" depart="2552.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_2128" depart="2553.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2129" depart="2554.80" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2130" depart="2556.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2131" depart="2557.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2132" depart="2558.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2133" depart="2559.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2134" depart="2560.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2135" depart="2562.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2136" depart="2563.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2137" depart="2564.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2138" depart="2565.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2139" depart="2566.80" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2140" depart="2568.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_2141" depart="2569.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2142" depart="2570.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2143" depart="2571.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2144" depart="2572.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2145" depart="2574.00" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2146" depart="2575.20" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2147" depart="2576.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2148" depart="2577.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2149" depart="2578.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2150" depart="2580.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2151" depart="2581.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2152" depart="2582.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2153" depart="2583.60" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_2154" depart="2584.80" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2155" depart="2586.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2156" depart="2587.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2157" depart="2588.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2158" depart="2589.60" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2159" depart="2590.80" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2160" depart="2592.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2161" depart="2593.20" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2162" depart="2594.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2163" depart="2595.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2164" depart="2596.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2165" depart="2598.00" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2166" depart="2599.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2167" depart="2600.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_2168" depart="2601.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2169" depart="2602.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2170" depart="2604.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2171" depart="2605.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2172" depart="2606.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2173" depart="2607.60" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2174" depart="2608.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2175" depart="2610.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2176" depart="2611.20" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_2177" depart="2612.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2178" depart="2613.60" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2179" depart="2614.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2180" depart="2616.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2181" depart="2617.20" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2182" depart="2618.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2183" depart="2619.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2184" depart="2620.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2185" depart="2622.00" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2186" depart="2623.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2187" depart="2624.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2188" depart="2625.60" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2189" depart="2626.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2190" depart="2628.00" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2191" depart="2629.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2192" depart="2630.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2193" depart="2631.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2194" depart="2632.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2195" depart="2634.00" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2196" depart="2635.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_2197" depart="2636.40" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2198" depart="2637.60" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_2199" depart="2638.80" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2200" depart="2640.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2201" depart="2641.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2202" depart="2642.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2203" depart="2643.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2204" depart="2644.80" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2205" depart="2646.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2206" depart="2647.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2207" depart="2648.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2208" depart="2649.60" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2209" depart="2650.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2210" depart="2652.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2211" depart="2653.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2212" depart="2654.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2213" depart="2655.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2214" depart="2656.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2215" depart="2658.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2216" depart="2659.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_2217" depart="2660.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2218" depart="2661.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2219" depart="2662.80" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2220" depart="2664.00" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2221" depart="2665.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2222" depart="2666.40" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2223" depart="2667.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2224" depart="2668.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2225" depart="2670.00" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2226" depart="2671.20" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2227" depart="2672.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2228" depart="2673.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2229" depart="2674.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_2230" depart="2676.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2231" depart="2677.20" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2232" depart="2678.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2233" depart="2679.60" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2234" depart="2680.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2235" depart="2682.00" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2236" depart="2683.20" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_2237" depart="2684.40" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2238" depart="2685.60" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_2239" depart="2686.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2240" depart="2688.00" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2241" depart="2689.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2242" depart="2690.40" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2243" depart="2691.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2244" depart="2692.80" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_2245" depart="2694.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2246" depart="2695.20" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2247" depart="2696.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_2248" depart="2697.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2249" depart="2698.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2250" depart="2700.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2251" depart="2701.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_2252" depart="2702.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2253" depart="2703.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2254" depart="2704.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2255" depart="2706.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2256" depart="2707.20" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2257" depart="2708.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2258" depart="2709.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2259" depart="2710.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2260" depart="2712.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_2261" depart="2713.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2262" depart="2714.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2263" depart="2715.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2264" depart="2716.80" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_2265" depart="2718.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2266" depart="2719.20" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2267" depart="2720.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2268" depart="2721.60" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2269" depart="2722.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2270" depart="2724.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2271" depart="2725.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2272" depart="2726.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2273" depart="2727.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2274" depart="2728.80" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2275" depart="2730.00" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2276" depart="2731.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2277" depart="2732.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2278" depart="2733.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2279" depart="2734.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2280" depart="2736.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2281" depart="2737.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2282" depart="2738.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2283" depart="2739.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2284" depart="2740.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2285" depart="2742.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2286" depart="2743.20" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2287" depart="2744.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2288" depart="2745.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2289" depart="2746.80" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2290" depart="2748.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2291" depart="2749.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2292" depart="2750.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2293" depart="2751.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2294" depart="2752.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2295" depart="2754.00" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2296" depart="2755.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2297" depart="2756.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2298" depart="2757.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2299" depart="2758.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2300" depart="2760.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2301" depart="2761.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2302" depart="2762.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_2303" depart="2763.60" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2304" depart="2764.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_2305" depart="2766.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2306" depart="2767.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2307" depart="2768.40" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2308" depart="2769.60" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2309" depart="2770.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2310" depart="2772.00" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2311" depart="2773.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2312" depart="2774.40" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2313" depart="2775.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2314" depart="2776.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2315" depart="2778.00" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2316" depart="2779.20" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2317" depart="2780.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5_2318" depart="2781.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2319" depart="2782.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2320" depart="2784.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2321" depart="2785.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2322" depart="2786.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2323" depart="2787.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2324" depart="2788.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2325" depart="2790.00" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2326" depart="2791.20" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2327" depart="2792.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2328" depart="2793.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2329" depart="2794.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2330" depart="2796.00" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2331" depart="2797.20" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5_2332" depart="2798.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2333" depart="2799.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2334" depart="2800.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2335" depart="2802.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2336" depart="2803.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2337" depart="2804.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_2338" depart="2805.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2339" depart="2806.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2340" depart="2808.00" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2341" depart="2809.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2342" depart="2810.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2343" depart="2811.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2344" depart="2812.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2345" depart="2814.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2346" depart="2815.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2347" depart="2816.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2348" depart="2817.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2349" depart="2818.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2350" depart="2820.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_2351" depart="2821.20" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2352" depart="2822.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2353" depart="2823.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2354" depart="2824.80" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2355" depart="2826.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2356" depart="2827.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2357" depart="2828.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2358" depart="2829.60" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2359" depart="2830.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2360" depart="2832.00" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5_2361" depart="2833.20" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2362" depart="2834.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2363" depart="2835.60" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_2364" depart="2836.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_2365" depart="2838.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2366" depart="2839.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2367" depart="2840.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_2368" depart="2841.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2369" depart="2842.80" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2370" depart="2844.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_2371" depart="2845.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2372" depart="2846.40" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2373" depart="2847.60" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2374" depart="2848.80" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2375" depart="2850.00" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2376" depart="2851.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_2377" depart="2852.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5_2378" depart="2853.60" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2379" depart="2854.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2380" depart="2856.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2381" depart="2857.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_2382" depart="2858.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2383" depart="2859.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2384" depart="2860.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2385" depart="2862.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2386" depart="2863.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2387" depart="2864.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2388" depart="2865.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2389" depart="2866.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2390" depart="2868.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2391" depart="2869.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2392" depart="2870.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2393" depart="2871.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2394" depart="2872.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2395" depart="2874.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_2396" depart="2875.20" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2397" depart="2876.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2398" depart="2877.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2399" depart="2878.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2400" depart="2880.00" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2401" depart="2881.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2402" depart="2882.40" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2403" depart="2883.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2404" depart="2884.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2405" depart="2886.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2406" depart="2887.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2407" depart="2888.40" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2408" depart="2889.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2409" depart="2890.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2410" depart="2892.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2411" depart="2893.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2412" depart="2894.40" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2413" depart="2895.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2414" depart="2896.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2415" depart="2898.00" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2416" depart="2899.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_2417" depart="2900.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_2418" depart="2901.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_2419" depart="2902.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2420" depart="2904.00" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2421" depart="2905.20" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2422" depart="2906.40" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2423" depart="2907.60" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2424" depart="2908.80" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2425" depart="2910.00" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2426" depart="2911.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2427" depart="2912.40" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2428" depart="2913.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2429" depart="2914.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2430" depart="2916.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2431" depart="2917.20" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2432" depart="2918.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2433" depart="2919.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2434" depart="2920.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2435" depart="2922.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_2436" depart="2923.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2437" depart="2924.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2438" depart="2925.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2439" depart="2926.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2440" depart="2928.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2441" depart="2929.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2442" depart="2930.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2443" depart="2931.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2444" depart="2932.80" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2445" depart="2934.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2446" depart="2935.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2447" depart="2936.40" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2448" depart="2937.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2449" depart="2938.80" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2450" depart="2940.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2451" depart="2941.20" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2452" depart="2942.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2453" depart="2943.60" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2454" depart="2944.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_2455" depart="2946.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2456" depart="2947.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2457" depart="2948.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2458" depart="2949.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2459" depart="2950.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2460" depart="2952.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2461" depart="2953.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2462" depart="2954.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2463" depart="2955.60" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2464" depart="2956.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2465" depart="2958.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_2466" depart="2959.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2467" depart="2960.40" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2468" depart="2961.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2469" depart="2962.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5_2470" depart="2964.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2471" depart="2965.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2472" depart="2966.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2473" depart="2967.60" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2474" depart="2968.80" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2475" depart="2970.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2476" depart="2971.20" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2477" depart="2972.40" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2478" depart="2973.60" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_2479" depart="2974.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2480" depart="2976.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_2481" depart="2977.20" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5_2482" depart="2978.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5_2483" depart="2979.60" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2484" depart="2980.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_2485" depart="2982.00" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2486" depart="2983.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2487" depart="2984.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2488" depart="2985.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2489" depart="2986.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2490" depart="2988.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2491" depart="2989.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2492" depart="2990.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2493" depart="2991.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2494" depart="2992.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_2495" depart="2994.00" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2496" depart="2995.20" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2497" depart="2996.40" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2498" depart="2997.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2499" depart="2998.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2500" depart="3000.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2501" depart="3001.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2502" depart="3002.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2503" depart="3003.60" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2504" depart="3004.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2505" depart="3006.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2506" depart="3007.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2507" depart="3008.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2508" depart="3009.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2509" depart="3010.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2510" depart="3012.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2511" depart="3013.20" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2512" depart="3014.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2513" depart="3015.60" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2514" depart="3016.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_2515" depart="3018.00" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2516" depart="3019.20" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_2517" depart="3020.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2518" depart="3021.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_2519" depart="3022.80" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_2520" depart="3024.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2521" depart="3025.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2522" depart="3026.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2523" depart="3027.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5_2524" depart="3028.80" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2525" depart="3030.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2526" depart="3031.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_2527" depart="3032.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_2528" depart="3033.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2529" depart="3034.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2530" depart="3036.00" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2531" depart="3037.20" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2532" depart="3038.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2533" depart="3039.60" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2534" depart="3040.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2535" depart="3042.00" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2536" depart="3043.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2537" depart="3044.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2538" depart="3045.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2539" depart="3046.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2540" depart="3048.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_2541" depart="3049.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2542" depart="3050.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5_2543" depart="3051.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2544" depart="3052.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2545" depart="3054.00" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2546" depart="3055.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2547" depart="3056.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2548" depart="3057.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2549" depart="3058.80" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2550" depart="3060.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2551" depart="3061.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_2552" depart="3062.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2553" depart="3063.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2554" depart="3064.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2555" depart="3066.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2556" depart="3067.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2557" depart="3068.40" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2558" depart="3069.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_2559" depart="3070.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2560" depart="3072.00" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_2561" depart="3073.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2562" depart="3074.40" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2563" depart="3075.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2564" depart="3076.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2565" depart="3078.00" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_2566" depart="3079.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2567" depart="3080.40" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2568" depart="3081.60" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2569" depart="3082.80" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2570" depart="3084.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2571" depart="3085.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2572" depart="3086.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2573" depart="3087.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2574" depart="3088.80" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2575" depart="3090.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2576" depart="3091.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2577" depart="3092.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2578" depart="3093.60" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2579" depart="3094.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2580" depart="3096.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2581" depart="3097.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2582" depart="3098.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2583" depart="3099.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2584" depart="3100.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2585" depart="3102.00" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2586" depart="3103.20" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2587" depart="3104.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2588" depart="3105.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2589" depart="3106.80" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2590" depart="3108.00" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2591" depart="3109.20" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2592" depart="3110.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2593" depart="3111.60" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2594" depart="3112.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5_2595" depart="3114.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2596" depart="3115.20" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2597" depart="3116.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2598" depart="3117.60" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2599" depart="3118.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2600" depart="3120.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2601" depart="3121.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2602" depart="3122.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2603" depart="3123.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2604" depart="3124.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2605" depart="3126.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2606" depart="3127.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5_2607" depart="3128.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2608" depart="3129.60" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2609" depart="3130.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2610" depart="3132.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2611" depart="3133.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2612" depart="3134.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2613" depart="3135.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2614" depart="3136.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2615" depart="3138.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2616" depart="3139.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2617" depart="3140.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2618" depart="3141.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2619" depart="3142.80" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2620" depart="3144.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2621" depart="3145.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2622" depart="3146.40" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2623" depart="3147.60" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2624" depart="3148.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2625" depart="3150.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2626" depart="3151.20" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2627" depart="3152.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2628" depart="3153.60" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2629" depart="3154.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_2630" depart="3156.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2631" depart="3157.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2632" depart="3158.40" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2633" depart="3159.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2634" depart="3160.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2635" depart="3162.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2636" depart="3163.20" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2637" depart="3164.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2638" depart="3165.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2639" depart="3166.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2640" depart="3168.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2641" depart="3169.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2642" depart="3170.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2643" depart="3171.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2644" depart="3172.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_2645" depart="3174.00" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2646" depart="3175.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2647" depart="3176.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2648" depart="3177.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2649" depart="3178.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2650" depart="3180.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2651" depart="3181.20" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2652" depart="3182.40" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2653" depart="3183.60" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_2654" depart="3184.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2655" depart="3186.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2656" depart="3187.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2657" depart="3188.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2658" depart="3189.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2659" depart="3190.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2660" depart="3192.00" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2661" depart="3193.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2662" depart="3194.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2663" depart="3195.60" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2664" depart="3196.80" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2665" depart="3198.00" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2666" depart="3199.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2667" depart="3200.40" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2668" depart="3201.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2669" depart="3202.80" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5_2670" depart="3204.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2671" depart="3205.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2672" depart="3206.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2673" depart="3207.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_2674" depart="3208.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2675" depart="3210.00" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2676" depart="3211.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2677" depart="3212.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2678" depart="3213.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2679" depart="3214.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2680" depart="3216.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2681" depart="3217.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2682" depart="3218.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_2683" depart="3219.60" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2684" depart="3220.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2685" depart="3222.00" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_2686" depart="3223.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2687" depart="3224.40" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2688" depart="3225.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2689" depart="3226.80" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2690" depart="3228.00" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2691" depart="3229.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2692" depart="3230.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5_2693" depart="3231.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2694" depart="3232.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2695" depart="3234.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2696" depart="3235.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2697" depart="3236.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2698" depart="3237.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2699" depart="3238.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2700" depart="3240.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2701" depart="3241.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2702" depart="3242.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_2703" depart="3243.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2704" depart="3244.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2705" depart="3246.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2706" depart="3247.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2707" depart="3248.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2708" depart="3249.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2709" depart="3250.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5_2710" depart="3252.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2711" depart="3253.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2712" depart="3254.40" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2713" depart="3255.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2714" depart="3256.80" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_2715" depart="3258.00" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2716" depart="3259.20" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2717" depart="3260.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2718" depart="3261.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2719" depart="3262.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2720" depart="3264.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2721" depart="3265.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_2722" depart="3266.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2723" depart="3267.60" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2724" depart="3268.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2725" depart="3270.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2726" depart="3271.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2727" depart="3272.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2728" depart="3273.60" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2729" depart="3274.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2730" depart="3276.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2731" depart="3277.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2732" depart="3278.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2733" depart="3279.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2734" depart="3280.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2735" depart="3282.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2736" depart="3283.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2737" depart="3284.40" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2738" depart="3285.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2739" depart="3286.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2740" depart="3288.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2741" depart="3289.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2742" depart="3290.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2743" depart="3291.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2744" depart="3292.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2745" depart="3294.00" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2746" depart="3295.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2747" depart="3296.40" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2748" depart="3297.60" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2749" depart="3298.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2750" depart="3300.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2751" depart="3301.20" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2752" depart="3302.40" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2753" depart="3303.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2754" depart="3304.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2755" depart="3306.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2756" depart="3307.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2757" depart="3308.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2758" depart="3309.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2759" depart="3310.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5_2760" depart="3312.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5_2761" depart="3313.20" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2762" depart="3314.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2763" depart="3315.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_2764" depart="3316.80" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2765" depart="3318.00" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_2766" depart="3319.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2767" depart="3320.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2768" depart="3321.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2769" depart="3322.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2770" depart="3324.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2771" depart="3325.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2772" depart="3326.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2773" depart="3327.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2774" depart="3328.80" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5_2775" depart="3330.00" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5_2776" depart="3331.20" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2777" depart="3332.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2778" depart="3333.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2779" depart="3334.80" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2780" depart="3336.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2781" depart="3337.20" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2782" depart="3338.40" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2783" depart="3339.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2784" depart="3340.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5_2785" depart="3342.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2786" depart="3343.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2787" depart="3344.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2788" depart="3345.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2789" depart="3346.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2790" depart="3348.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2791" depart="3349.20" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5_2792" depart="3350.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2793" depart="3351.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2794" depart="3352.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2795" depart="3354.00" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2796" depart="3355.20" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2797" depart="3356.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2798" depart="3357.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2799" depart="3358.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2800" depart="3360.00" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2801" depart="3361.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2802" depart="3362.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2803" depart="3363.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2804" depart="3364.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2805" depart="3366.00" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2806" depart="3367.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2807" depart="3368.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_2808" depart="3369.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_2809" depart="3370.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2810" depart="3372.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2811" depart="3373.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2812" depart="3374.40" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2813" depart="3375.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2814" depart="3376.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2815" depart="3378.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2816" depart="3379.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_2817" depart="3380.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2818" depart="3381.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2819" depart="3382.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_2820" depart="3384.00" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2821" depart="3385.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_2822" depart="3386.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5_2823" depart="3387.60" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5_2824" depart="3388.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5_2825" depart="3390.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2826" depart="3391.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2827" depart="3392.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5_2828" depart="3393.60" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2829" depart="3394.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2830" depart="3396.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2831" depart="3397.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2832" depart="3398.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2833" depart="3399.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2834" depart="3400.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2835" depart="3402.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2836" depart="3403.20" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_2837" depart="3404.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2838" depart="3405.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2839" depart="3406.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2840" depart="3408.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2841" depart="3409.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2842" depart="3410.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2843" depart="3411.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5_2844" depart="3412.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2845" depart="3414.00" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2846" depart="3415.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2847" depart="3416.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2848" depart="3417.60" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2849" depart="3418.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2850" depart="3420.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2851" depart="3421.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2852" depart="3422.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2853" depart="3423.60" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2854" depart="3424.80" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2855" depart="3426.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2856" depart="3427.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2857" depart="3428.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2858" depart="3429.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2859" depart="3430.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2860" depart="3432.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2861" depart="3433.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2862" depart="3434.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2863" depart="3435.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2864" depart="3436.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2865" depart="3438.00" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2866" depart="3439.20" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5_2867" depart="3440.40" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2868" depart="3441.60" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2869" depart="3442.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2870" depart="3444.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2871" depart="3445.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2872" depart="3446.40" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2873" depart="3447.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2874" depart="3448.80" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2875" depart="3450.00" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2876" depart="3451.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2877" depart="3452.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2878" depart="3453.60" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2879" depart="3454.80" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2880" depart="3456.00" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2881" depart="3457.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5_2882" depart="3458.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2883" depart="3459.60" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2884" depart="3460.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2885" depart="3462.00" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2886" depart="3463.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2887" depart="3464.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2888" depart="3465.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_2889" depart="3466.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2890" depart="3468.00" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2891" depart="3469.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2892" depart="3470.40" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2893" depart="3471.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2894" depart="3472.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2895" depart="3474.00" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2896" depart="3475.20" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2897" depart="3476.40" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2898" depart="3477.60" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_2899" depart="3478.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2900" depart="3480.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5_2901" depart="3481.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2902" depart="3482.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2903" depart="3483.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2904" depart="3484.80" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2905" depart="3486.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2906" depart="3487.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2907" depart="3488.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2908" depart="3489.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2909" depart="3490.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2910" depart="3492.00" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2911" depart="3493.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2912" depart="3494.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2913" depart="3495.60" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2914" depart="3496.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5_2915" depart="3498.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2916" depart="3499.20" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5_2917" depart="3500.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2918" depart="3501.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2919" depart="3502.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2920" depart="3504.00" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2921" depart="3505.20" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5_2922" depart="3506.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2923" depart="3507.60" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5_2924" depart="3508.80" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2925" depart="3510.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2926" depart="3511.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2927" depart="3512.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5_2928" depart="3513.60" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2929" depart="3514.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2930" depart="3516.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2931" depart="3517.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2932" depart="3518.40" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_2933" depart="3519.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5_2934" depart="3520.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2935" depart="3522.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5_2936" depart="3523.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2937" depart="3524.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2938" depart="3525.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5_2939" depart="3526.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5_2940" depart="3528.00" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2941" depart="3529.20" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2942" depart="3530.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5_2943" depart="3531.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2944" depart="3532.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2945" depart="3534.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2946" depart="3535.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2947" depart="3536.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2948" depart="3537.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5_2949" depart="3538.80" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2950" depart="3540.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2951" depart="3541.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2952" depart="3542.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5_2953" depart="3543.60" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2954" depart="3544.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5_2955" depart="3546.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2956" depart="3547.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2957" depart="3548.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5_2958" depart="3549.60" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2959" depart="3550.80" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5_2960" depart="3552.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2961" depart="3553.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5_2962" depart="3554.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2963" depart="3555.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2964" depart="3556.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2965" depart="3558.00" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2966" depart="3559.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5_2967" depart="3560.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2968" depart="3561.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5_2969" depart="3562.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2970" depart="3564.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2971" depart="3565.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2972" depart="3566.40" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5_2973" depart="3567.60" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5_2974" depart="3568.80" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5_2975" depart="3570.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2976" depart="3571.20" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5_2977" depart="3572.40" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2978" depart="3573.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5_2979" depart="3574.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5_2980" depart="3576.00" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5_2981" depart="3577.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2982" depart="3578.40" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5_2983" depart="3579.60" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2984" depart="3580.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2985" depart="3582.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2986" depart="3583.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5_2987" depart="3584.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2988" depart="3585.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2989" depart="3586.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5_2990" depart="3588.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2991" depart="3589.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5_2992" depart="3590.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5_2993" depart="3591.60" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5_2994" depart="3592.80" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5_2995" depart="3594.00" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2996" depart="3595.20" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5_2997" depart="3596.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5_2998" depart="3597.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_2999" depart="3598.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5_3000" depart="3600.00" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2left2"/>
    </vehicle>
</routes>
