<?xml version="1.0" encoding="UTF-8"?>



<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="grid3x5-heavy_0" depart="0.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1" depart="0.90" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2" depart="1.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3" depart="2.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_4" depart="3.60" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_5" depart="4.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_6" depart="5.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_7" depart="6.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_8" depart="7.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_9" depart="8.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_10" depart="9.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_11" depart="9.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_12" depart="10.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_13" depart="11.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_14" depart="12.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_15" depart="13.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_16" depart="14.40" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_17" depart="15.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_18" depart="16.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_19" depart="17.10" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_20" depart="18.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_21" depart="18.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_22" depart="19.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_23" depart="20.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_24" depart="21.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_25" depart="22.50" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_26" depart="23.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_27" depart="24.30" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_28" depart="25.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_29" depart="26.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_30" depart="27.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_31" depart="27.90" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_32" depart="28.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_33" depart="29.70" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_34" depart="30.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_35" depart="31.50" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_36" depart="32.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_37" depart="33.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_38" depart="34.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_39" depart="35.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_40" depart="36.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_41" depart="36.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_42" depart="37.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_43" depart="38.70" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_44" depart="39.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_45" depart="40.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_46" depart="41.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_47" depart="42.30" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_48" depart="43.20" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_49" depart="44.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_50" depart="45.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_51" depart="45.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_52" depart="46.80" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_53" depart="47.70" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_54" depart="48.60" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_55" depart="49.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_56" depart="50.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_57" depart="51.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_58" depart="52.20" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_59" depart="53.10" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_60" depart="54.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_61" depart="54.90" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_62" depart="55.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_63" depart="56.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_64" depart="57.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_65" depart="58.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_66" depart="59.40" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_67" depart="60.30" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_68" depart="61.20" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_69" depart="62.10" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_70" depart="63.00" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_71" depart="63.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_72" depart="64.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_73" depart="65.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_74" depart="66.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_75" depart="67.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_76" depart="68.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_77" depart="69.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_78" depart="70.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_79" depart="71.10" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_80" depart="72.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_81" depart="72.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_82" depart="73.80" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_83" depart="74.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_84" depart="75.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_85" depart="76.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_86" depart="77.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_87" depart="78.30" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_88" depart="79.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_89" depart="80.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_90" depart="81.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_91" depart="81.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_92" depart="82.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_93" depart="83.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_94" depart="84.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_95" depart="85.50" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_96" depart="86.40" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_97" depart="87.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_98" depart="88.20" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_99" depart="89.10" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_100" depart="90.00" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_101" depart="90.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_102" depart="91.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_103" depart="92.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_104" depart="93.60" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_105" depart="94.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_106" depart="95.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_107" depart="96.30" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_108" depart="97.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_109" depart="98.10" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_110" depart="99.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_111" depart="99.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_112" depart="100.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_113" depart="101.70" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_114" depart="102.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_115" depart="103.50" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_116" depart="104.40" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_117" depart="105.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_118" depart="106.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_119" depart="107.10" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_120" depart="108.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_121" depart="108.90" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_122" depart="109.80" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_123" depart="110.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_124" depart="111.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_125" depart="112.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_126" depart="113.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_127" depart="114.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_128" depart="115.20" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_129" depart="116.10" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_130" depart="117.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_131" depart="117.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_132" depart="118.80" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_133" depart="119.70" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_134" depart="120.60" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_135" depart="121.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_136" depart="122.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_137" depart="123.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_138" depart="124.20" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_139" depart="125.10" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_140" depart="126.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_141" depart="126.90" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_142" depart="127.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_143" depart="128.70" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_144" depart="129.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_145" depart="130.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_146" depart="131.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_147" depart="132.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_148" depart="133.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_149" depart="134.10" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_150" depart="135.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_151" depart="135.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_152" depart="136.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_153" depart="137.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_154" depart="138.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_155" depart="139.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_156" depart="140.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_157" depart="141.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_158" depart="142.20" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_159" depart="143.10" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_160" depart="144.00" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_161" depart="144.90" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_162" depart="145.80" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_163" depart="146.70" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_164" depart="147.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_165" depart="148.50" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_166" depart="149.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_167" depart="150.30" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_168" depart="151.20" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_169" depart="152.10" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_170" depart="153.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_171" depart="153.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_172" depart="154.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_173" depart="155.70" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_174" depart="156.60" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_175" depart="157.50" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_176" depart="158.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_177" depart="159.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_178" depart="160.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_179" depart="161.10" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_180" depart="162.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_181" depart="162.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_182" depart="163.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_183" depart="164.70" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_184" depart="165.60" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_185" depart="166.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_186" depart="167.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_187" depart="168.30" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_188" depart="169.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_189" depart="170.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_190" depart="171.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_191" depart="171.90" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_192" depart="172.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_193" depart="173.70" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_194" depart="174.60" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_195" depart="175.50" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_196" depart="176.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_197" depart="177.30" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_198" depart="178.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_199" depart="179.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_200" depart="180.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_201" depart="180.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_202" depart="181.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_203" depart="182.70" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_204" depart="183.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_205" depart="184.50" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_206" depart="185.40" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_207" depart="186.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_208" depart="187.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_209" depart="188.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_210" depart="189.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_211" depart="189.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_212" depart="190.80" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_213" depart="191.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_214" depart="192.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_215" depart="193.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_216" depart="194.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_217" depart="195.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_218" depart="196.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_219" depart="197.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_220" depart="198.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_221" depart="198.90" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_222" depart="199.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_223" depart="200.70" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_224" depart="201.60" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_225" depart="202.50" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_226" depart="203.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_227" depart="204.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_228" depart="205.20" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_229" depart="206.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_230" depart="207.00" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_231" depart="207.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_232" depart="208.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_233" depart="209.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_234" depart="210.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_235" depart="211.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_236" depart="212.40" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_237" depart="213.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_238" depart="214.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_239" depart="215.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_240" depart="216.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_241" depart="216.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_242" depart="217.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_243" depart="218.70" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_244" depart="219.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_245" depart="220.50" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_246" depart="221.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_247" depart="222.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_248" depart="223.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_249" depart="224.10" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_250" depart="225.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_251" depart="225.90" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_252" depart="226.80" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_253" depart="227.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_254" depart="228.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_255" depart="229.50" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_256" depart="230.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_257" depart="231.30" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_258" depart="232.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_259" depart="233.10" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_260" depart="234.00" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_261" depart="234.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_262" depart="235.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_263" depart="236.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_264" depart="237.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_265" depart="238.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_266" depart="239.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_267" depart="240.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_268" depart="241.20" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_269" depart="242.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_270" depart="243.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_271" depart="243.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_272" depart="244.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_273" depart="245.70" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_274" depart="246.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_275" depart="247.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_276" depart="248.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_277" depart="249.30" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_278" depart="250.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_279" depart="251.10" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_280" depart="252.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_281" depart="252.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_282" depart="253.80" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_283" depart="254.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_284" depart="255.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_285" depart="256.50" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_286" depart="257.40" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_287" depart="258.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_288" depart="259.20" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_289" depart="260.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_290" depart="261.00" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_291" depart="261.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_292" depart="262.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_293" depart="263.70" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_294" depart="264.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_295" depart="265.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_296" depart="266.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_297" depart="267.30" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_298" depart="268.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_299" depart="269.10" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_300" depart="270.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_301" depart="270.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_302" depart="271.80" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_303" depart="272.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_304" depart="273.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_305" depart="274.50" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_306" depart="275.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_307" depart="276.30" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_308" depart="277.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_309" depart="278.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_310" depart="279.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_311" depart="279.90" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_312" depart="280.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_313" depart="281.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_314" depart="282.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_315" depart="283.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_316" depart="284.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_317" depart="285.30" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_318" depart="286.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_319" depart="287.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_320" depart="288.00" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_321" depart="288.90" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_322" depart="289.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_323" depart="290.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_324" depart="291.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_325" depart="292.50" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_326" depart="293.40" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_327" depart="294.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_328" depart="295.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_329" depart="296.10" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_330" depart="297.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_331" depart="297.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_332" depart="298.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_333" depart="299.70" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_334" depart="300.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_335" depart="301.50" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_336" depart="302.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_337" depart="303.30" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_338" depart="304.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_339" depart="305.10" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_340" depart="306.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_341" depart="306.90" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_342" depart="307.80" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_343" depart="308.70" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_344" depart="309.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_345" depart="310.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_346" depart="311.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_347" depart="312.30" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_348" depart="313.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_349" depart="314.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_350" depart="315.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_351" depart="315.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_352" depart="316.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_353" depart="317.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_354" depart="318.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_355" depart="319.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_356" depart="320.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_357" depart="321.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_358" depart="322.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_359" depart="323.10" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_360" depart="324.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_361" depart="324.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_362" depart="325.80" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_363" depart="326.70" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_364" depart="327.60" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_365" depart="328.50" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_366" depart="329.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_367" depart="330.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_368" depart="331.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_369" depart="332.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_370" depart="333.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_371" depart="333.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_372" depart="334.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_373" depart="335.70" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_374" depart="336.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_375" depart="337.50" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_376" depart="338.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_377" depart="339.30" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_378" depart="340.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_379" depart="341.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_380" depart="342.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_381" depart="342.90" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_382" depart="343.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_383" depart="344.70" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_384" depart="345.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_385" depart="346.50" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_386" depart="347.40" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_387" depart="348.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_388" depart="349.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_389" depart="350.10" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_390" depart="351.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_391" depart="351.90" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_392" depart="352.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_393" depart="353.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_394" depart="354.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_395" depart="355.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_396" depart="356.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_397" depart="357.30" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_398" depart="358.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_399" depart="359.10" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_400" depart="360.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_401" depart="360.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_402" depart="361.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_403" depart="362.70" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_404" depart="363.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_405" depart="364.50" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_406" depart="365.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_407" depart="366.30" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_408" depart="367.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_409" depart="368.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_410" depart="369.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_411" depart="369.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_412" depart="370.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_413" depart="371.70" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_414" depart="372.60" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_415" depart="373.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_416" depart="374.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_417" depart="375.30" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_418" depart="376.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_419" depart="377.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_420" depart="378.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_421" depart="378.90" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_422" depart="379.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_423" depart="380.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_424" depart="381.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_425" depart="382.50" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_426" depart="383.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_427" depart="384.30" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_428" depart="385.20" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_429" depart="386.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_430" depart="387.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_431" depart="387.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_432" depart="388.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_433" depart="389.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_434" depart="390.60" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_435" depart="391.50" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_436" depart="392.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_437" depart="393.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_438" depart="394.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_439" depart="395.10" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_440" depart="396.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_441" depart="396.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_442" depart="397.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_443" depart="398.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_444" depart="399.60" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_445" depart="400.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_446" depart="401.40" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_447" depart="402.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_448" depart="403.20" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_449" depart="404.10" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_450" depart="405.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_451" depart="405.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_452" depart="406.80" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_453" depart="407.70" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_454" depart="408.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_455" depart="409.50" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_456" depart="410.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_457" depart="411.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_458" depart="412.20" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_459" depart="413.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_460" depart="414.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_461" depart="414.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_462" depart="415.80" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_463" depart="416.70" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_464" depart="417.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_465" depart="418.50" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_466" depart="419.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_467" depart="420.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_468" depart="421.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_469" depart="422.10" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_470" depart="423.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_471" depart="423.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_472" depart="424.80" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_473" depart="425.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_474" depart="426.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_475" depart="427.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_476" depart="428.40" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_477" depart="429.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_478" depart="430.20" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_479" depart="431.10" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_480" depart="432.00" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_481" depart="432.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_482" depart="433.80" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_483" depart="434.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_484" depart="435.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_485" depart="436.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_486" depart="437.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_487" depart="438.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_488" depart="439.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_489" depart="440.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_490" depart="441.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_491" depart="441.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_492" depart="442.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_493" depart="443.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_494" depart="444.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_495" depart="445.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_496" depart="446.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_497" depart="447.30" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_498" depart="448.20" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_499" depart="449.10" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_500" depart="450.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_501" depart="450.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_502" depart="451.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_503" depart="452.70" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_504" depart="453.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_505" depart="454.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_506" depart="455.40" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_507" depart="456.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_508" depart="457.20" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_509" depart="458.10" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_510" depart="459.00" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_511" depart="459.90" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_512" depart="460.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_513" depart="461.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_514" depart="462.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_515" depart="463.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_516" depart="464.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_517" depart="465.30" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_518" depart="466.20" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_519" depart="467.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_520" depart="468.00" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_521" depart="468.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_522" depart="469.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_523" depart="470.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_524" depart="471.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_525" depart="472.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_526" depart="473.40" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_527" depart="474.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_528" depart="475.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_529" depart="476.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_530" depart="477.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_531" depart="477.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_532" depart="478.80" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_533" depart="479.70" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_534" depart="480.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_535" depart="481.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_536" depart="482.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_537" depart="483.30" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_538" depart="484.20" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_539" depart="485.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_540" depart="486.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_541" depart="486.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_542" depart="487.80" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_543" depart="488.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_544" depart="489.60" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_545" depart="490.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_546" depart="491.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_547" depart="492.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_548" depart="493.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_549" depart="494.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_550" depart="495.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_551" depart="495.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_552" depart="496.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_553" depart="497.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_554" depart="498.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_555" depart="499.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_556" depart="500.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_557" depart="501.30" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_558" depart="502.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_559" depart="503.10" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_560" depart="504.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_561" depart="504.90" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_562" depart="505.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_563" depart="506.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_564" depart="507.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_565" depart="508.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_566" depart="509.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_567" depart="510.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_568" depart="511.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_569" depart="512.10" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_570" depart="513.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_571" depart="513.90" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_572" depart="514.80" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_573" depart="515.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_574" depart="516.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_575" depart="517.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_576" depart="518.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_577" depart="519.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_578" depart="520.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_579" depart="521.10" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_580" depart="522.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_581" depart="522.90" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_582" depart="523.80" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_583" depart="524.70" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_584" depart="525.60" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_585" depart="526.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_586" depart="527.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_587" depart="528.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_588" depart="529.20" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_589" depart="530.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_590" depart="531.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_591" depart="531.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_592" depart="532.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_593" depart="533.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_594" depart="534.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_595" depart="535.50" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_596" depart="536.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_597" depart="537.30" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_598" depart="538.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_599" depart="539.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_600" depart="540.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_601" depart="540.90" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_602" depart="541.80" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_603" depart="542.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_604" depart="543.60" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_605" depart="544.50" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_606" depart="545.40" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_607" depart="546.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_608" depart="547.20" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_609" depart="548.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_610" depart="549.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_611" depart="549.90" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_612" depart="550.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_613" depart="551.70" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_614" depart="552.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_615" depart="553.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_616" depart="554.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_617" depart="555.30" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_618" depart="556.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_619" depart="557.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_620" depart="558.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_621" depart="558.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_622" depart="559.80" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_623" depart="560.70" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_624" depart="561.60" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_625" depart="562.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_626" depart="563.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_627" depart="564.30" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_628" depart="565.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_629" depart="566.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_630" depart="567.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_631" depart="567.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_632" depart="568.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_633" depart="569.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_634" depart="570.60" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_635" depart="571.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_636" depart="572.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_637" depart="573.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_638" depart="574.20" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_639" depart="575.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_640" depart="576.00" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_641" depart="576.90" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_642" depart="577.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_643" depart="578.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_644" depart="579.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_645" depart="580.50" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_646" depart="581.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_647" depart="582.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_648" depart="583.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_649" depart="584.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_650" depart="585.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_651" depart="585.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_652" depart="586.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_653" depart="587.70" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_654" depart="588.60" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_655" depart="589.50" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_656" depart="590.40" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_657" depart="591.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_658" depart="592.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_659" depart="593.10" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_660" depart="594.00" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_661" depart="594.90" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_662" depart="595.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_663" depart="596.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_664" depart="597.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_665" depart="598.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_666" depart="599.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_667" depart="600.30" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_668" depart="601.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_669" depart="602.10" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_670" depart="603.00" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_671" depart="603.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_672" depart="604.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_673" depart="605.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_674" depart="606.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_675" depart="607.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_676" depart="608.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_677" depart="609.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_678" depart="610.20" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_679" depart="611.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_680" depart="612.00" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_681" depart="612.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_682" depart="613.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_683" depart="614.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_684" depart="615.60" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_685" depart="616.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_686" depart="617.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_687" depart="618.30" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_688" depart="619.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_689" depart="620.10" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_690" depart="621.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_691" depart="621.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_692" depart="622.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_693" depart="623.70" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_694" depart="624.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_695" depart="625.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_696" depart="626.40" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_697" depart="627.30" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_698" depart="628.20" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_699" depart="629.10" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_700" depart="630.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_701" depart="630.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_702" depart="631.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_703" depart="632.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_704" depart="633.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_705" depart="634.50" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_706" depart="635.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_707" depart="636.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_708" depart="637.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_709" depart="638.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_710" depart="639.00" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_711" depart="639.90" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_712" depart="640.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_713" depart="641.70" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_714" depart="642.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_715" depart="643.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_716" depart="644.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_717" depart="645.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_718" depart="646.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_719" depart="647.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_720" depart="648.00" departLane="best" departSpeed="max">
        <route edges="D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_721" depart="648.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_722" depart="649.80" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_723" depart="650.70" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_724" depart="651.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_725" depart="652.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_726" depart="653.40" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_727" depart="654.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_728" depart="655.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_729" depart="656.10" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_730" depart="657.00" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_731" depart="657.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_732" depart="658.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_733" depart="659.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_734" depart="660.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_735" depart="661.50" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_736" depart="662.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_737" depart="663.30" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_738" depart="664.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_739" depart="665.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_740" depart="666.00" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_741" depart="666.90" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_742" depart="667.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_743" depart="668.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_744" depart="669.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_745" depart="670.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_746" depart="671.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_747" depart="672.30" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_748" depart="673.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_749" depart="674.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_750" depart="675.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_751" depart="675.90" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_752" depart="676.80" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_753" depart="677.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_754" depart="678.60" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_755" depart="679.50" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_756" depart="680.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_757" depart="681.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_758" depart="682.20" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_759" depart="683.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_760" depart="684.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_761" depart="684.90" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_762" depart="685.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_763" depart="686.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_764" depart="687.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_765" depart="688.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_766" depart="689.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_767" depart="690.30" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_768" depart="691.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_769" depart="692.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_770" depart="693.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_771" depart="693.90" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_772" depart="694.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_773" depart="695.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_774" depart="696.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_775" depart="697.50" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_776" depart="698.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_777" depart="699.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_778" depart="700.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_779" depart="701.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_780" depart="702.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_781" depart="702.90" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_782" depart="703.80" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_783" depart="704.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_784" depart="705.60" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_785" depart="706.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_786" depart="707.40" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_787" depart="708.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_788" depart="709.20" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_789" depart="710.10" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_790" depart="711.00" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_791" depart="711.90" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_792" depart="712.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_793" depart="713.70" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_794" depart="714.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_795" depart="715.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_796" depart="716.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_797" depart="717.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_798" depart="718.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_799" depart="719.10" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_800" depart="720.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_801" depart="720.90" departLane="best" departSpeed="max">
        <route edges="C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_802" depart="721.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_803" depart="722.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_804" depart="723.60" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_805" depart="724.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_806" depart="725.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_807" depart="726.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_808" depart="727.20" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_809" depart="728.10" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_810" depart="729.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_811" depart="729.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_812" depart="730.80" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_813" depart="731.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_814" depart="732.60" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_815" depart="733.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_816" depart="734.40" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_817" depart="735.30" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_818" depart="736.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_819" depart="737.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_820" depart="738.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_821" depart="738.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_822" depart="739.80" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_823" depart="740.70" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_824" depart="741.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_825" depart="742.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_826" depart="743.40" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_827" depart="744.30" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_828" depart="745.20" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_829" depart="746.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_830" depart="747.00" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_831" depart="747.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_832" depart="748.80" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_833" depart="749.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_834" depart="750.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_835" depart="751.50" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_836" depart="752.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_837" depart="753.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_838" depart="754.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_839" depart="755.10" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_840" depart="756.00" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_841" depart="756.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_842" depart="757.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_843" depart="758.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_844" depart="759.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_845" depart="760.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_846" depart="761.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_847" depart="762.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_848" depart="763.20" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_849" depart="764.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_850" depart="765.00" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_851" depart="765.90" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_852" depart="766.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_853" depart="767.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_854" depart="768.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_855" depart="769.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_856" depart="770.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_857" depart="771.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_858" depart="772.20" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_859" depart="773.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_860" depart="774.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_861" depart="774.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_862" depart="775.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_863" depart="776.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_864" depart="777.60" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_865" depart="778.50" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_866" depart="779.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_867" depart="780.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_868" depart="781.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_869" depart="782.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_870" depart="783.00" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_871" depart="783.90" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_872" depart="784.80" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_873" depart="785.70" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_874" depart="786.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_875" depart="787.50" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_876" depart="788.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_877" depart="789.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_878" depart="790.20" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_879" depart="791.10" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_880" depart="792.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_881" depart="792.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_882" depart="793.80" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_883" depart="794.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_884" depart="795.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_885" depart="796.50" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_886" depart="797.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_887" depart="798.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_888" depart="799.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_889" depart="800.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_890" depart="801.00" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_891" depart="801.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_892" depart="802.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_893" depart="803.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_894" depart="804.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_895" depart="805.50" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_896" depart="806.40" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_897" depart="807.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_898" depart="808.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_899" depart="809.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_900" depart="810.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_901" depart="810.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_902" depart="811.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_903" depart="812.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_904" depart="813.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_905" depart="814.50" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_906" depart="815.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_907" depart="816.30" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_908" depart="817.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_909" depart="818.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_910" depart="819.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_911" depart="819.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_912" depart="820.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_913" depart="821.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_914" depart="822.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_915" depart="823.50" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_916" depart="824.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_917" depart="825.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_918" depart="826.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_919" depart="827.10" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_920" depart="828.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_921" depart="828.90" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_922" depart="829.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_923" depart="830.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_924" depart="831.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_925" depart="832.50" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_926" depart="833.40" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_927" depart="834.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_928" depart="835.20" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_929" depart="836.10" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_930" depart="837.00" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_931" depart="837.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_932" depart="838.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_933" depart="839.70" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_934" depart="840.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_935" depart="841.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_936" depart="842.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_937" depart="843.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_938" depart="844.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_939" depart="845.10" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_940" depart="846.00" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_941" depart="846.90" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_942" depart="847.80" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_943" depart="848.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_944" depart="849.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_945" depart="850.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_946" depart="851.40" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_947" depart="852.30" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_948" depart="853.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_949" depart="854.10" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_950" depart="855.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_951" depart="855.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_952" depart="856.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_953" depart="857.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_954" depart="858.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_955" depart="859.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_956" depart="860.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_957" depart="861.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_958" depart="862.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_959" depart="863.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_960" depart="864.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_961" depart="864.90" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_962" depart="865.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_963" depart="866.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_964" depart="867.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_965" depart="868.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_966" depart="869.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_967" depart="870.30" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_968" depart="871.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_969" depart="872.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_970" depart="873.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_971" depart="873.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_972" depart="874.80" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_973" depart="875.70" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_974" depart="876.60" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_975" depart="877.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_976" depart="878.40" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_977" depart="879.30" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_978" depart="880.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_979" depart="881.10" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_980" depart="882.00" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_981" depart="882.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_982" depart="883.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_983" depart="884.70" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_984" depart="885.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_985" depart="886.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_986" depart="887.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_987" depart="888.30" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_988" depart="889.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_989" depart="890.10" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_990" depart="891.00" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_991" depart="891.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_992" depart="892.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_993" depart="893.70" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_994" depart="894.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_995" depart="895.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_996" depart="896.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_997" depart="897.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_998" depart="898.20" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_999" depart="899.10" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1000" depart="900.00" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1001" depart="900.90" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1002" depart="901.80" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1003" depart="902.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1004" depart="903.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1005" depart="904.50" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1006" depart="905.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1007" depart="906.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1008" depart="907.20" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1009" depart="908.10" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1010" depart="909.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1011" depart="909.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1012" depart="910.80" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1013" depart="911.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1014" depart="912.60" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1015" depart="913.50" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1016" depart="914.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1017" depart="915.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1018" depart="916.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1019" depart="917.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1020" depart="918.00" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1021" depart="918.90" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1022" depart="919.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1023" depart="920.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1024" depart="921.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1025" depart="922.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1026" depart="923.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1027" depart="924.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1028" depart="925.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1029" depart="926.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1030" depart="927.00" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1031" depart="927.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1032" depart="928.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1033" depart="929.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1034" depart="930.60" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1035" depart="931.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1036" depart="932.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1037" depart="933.30" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1038" depart="934.20" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1039" depart="935.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1040" depart="936.00" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1041" depart="936.90" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1042" depart="937.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1043" depart="938.70" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1044" depart="939.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1045" depart="940.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1046" depart="941.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1047" depart="942.30" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1048" depart="943.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1049" depart="944.10" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1050" depart="945.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1051" depart="945.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1052" depart="946.80" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1053" depart="947.70" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1054" depart="948.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1055" depart="949.50" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1056" depart="950.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1057" depart="951.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1058" depart="952.20" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1059" depart="953.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1060" depart="954.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1061" depart="954.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1062" depart="955.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1063" depart="956.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1064" depart="957.60" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1065" depart="958.50" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1066" depart="959.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1067" depart="960.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1068" depart="961.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1069" depart="962.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1070" depart="963.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1071" depart="963.90" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1072" depart="964.80" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1073" depart="965.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1074" depart="966.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1075" depart="967.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1076" depart="968.40" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1077" depart="969.30" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1078" depart="970.20" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1079" depart="971.10" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1080" depart="972.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1081" depart="972.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1082" depart="973.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1083" depart="974.70" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1084" depart="975.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1085" depart="976.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1086" depart="977.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1087" depart="978.30" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1088" depart="979.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1089" depart="980.10" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1090" depart="981.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1091" depart="981.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1092" depart="982.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1093" depart="983.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1094" depart="984.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1095" depart="985.50" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1096" depart="986.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1097" depart="987.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1098" depart="988.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1099" depart="989.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1100" depart="990.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1101" depart="990.90" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1102" depart="991.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1103" depart="992.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1104" depart="993.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1105" depart="994.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1106" depart="995.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1107" depart="996.30" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1108" depart="997.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1109" depart="998.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1110" depart="999.00" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1111" depart="999.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1112" depart="1000.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1113" depart="1001.70" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1114" depart="1002.60" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1115" depart="1003.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1116" depart="1004.40" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1117" depart="1005.30" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1118" depart="1006.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1119" depart="1007.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1120" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1121" depart="1008.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1122" depart="1009.80" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1123" depart="1010.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1124" depart="1011.60" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1125" depart="1012.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1126" depart="1013.40" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1127" depart="1014.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1128" depart="1015.20" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1129" depart="1016.10" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1130" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1131" depart="1017.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1132" depart="1018.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1133" depart="1019.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1134" depart="1020.60" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1135" depart="1021.50" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1136" depart="1022.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1137" depart="1023.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1138" depart="1024.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1139" depart="1025.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1140" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1141" depart="1026.90" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1142" depart="1027.80" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1143" depart="1028.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1144" depart="1029.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1145" depart="1030.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1146" depart="1031.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1147" depart="1032.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1148" depart="1033.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1149" depart="1034.10" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1150" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1151" depart="1035.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1152" depart="1036.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1153" depart="1037.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1154" depart="1038.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1155" depart="1039.50" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1156" depart="1040.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1157" depart="1041.30" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1158" depart="1042.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1159" depart="1043.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1160" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1161" depart="1044.90" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1162" depart="1045.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1163" depart="1046.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1164" depart="1047.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1165" depart="1048.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1166" depart="1049.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1167" depart="1050.30" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1168" depart="1051.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1169" depart="1052.10" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1170" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1171" depart="1053.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1172" depart="1054.80" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1173" depart="1055.70" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1174" depart="1056.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1175" depart="1057.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1176" depart="1058.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1177" depart="1059.30" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1178" depart="1060.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1179" depart="1061.10" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1180" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1181" depart="1062.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1182" depart="1063.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1183" depart="1064.70" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1184" depart="1065.60" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1185" depart="1066.50" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1186" depart="1067.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1187" depart="1068.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1188" depart="1069.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1189" depart="1070.10" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1190" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1191" depart="1071.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1192" depart="1072.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1193" depart="1073.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1194" depart="1074.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1195" depart="1075.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1196" depart="1076.40" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1197" depart="1077.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1198" depart="1078.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1199" depart="1079.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1200" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1201" depart="1080.90" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1202" depart="1081.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1203" depart="1082.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1204" depart="1083.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1205" depart="1084.50" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1206" depart="1085.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1207" depart="1086.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1208" depart="1087.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1209" depart="1088.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1210" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1211" depart="1089.90" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1212" depart="1090.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1213" depart="1091.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1214" depart="1092.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1215" depart="1093.50" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1216" depart="1094.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1217" depart="1095.30" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1218" depart="1096.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1219" depart="1097.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1220" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1221" depart="1098.90" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1222" depart="1099.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1223" depart="1100.70" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1224" depart="1101.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1225" depart="1102.50" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1226" depart="1103.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1227" depart="1104.30" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1228" depart="1105.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1229" depart="1106.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1230" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1231" depart="1107.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1232" depart="1108.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1233" depart="1109.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1234" depart="1110.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1235" depart="1111.50" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1236" depart="1112.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1237" depart="1113.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1238" depart="1114.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1239" depart="1115.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1240" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1241" depart="1116.90" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1242" depart="1117.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1243" depart="1118.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1244" depart="1119.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1245" depart="1120.50" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1246" depart="1121.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1247" depart="1122.30" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1248" depart="1123.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1249" depart="1124.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1250" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1251" depart="1125.90" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1252" depart="1126.80" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1253" depart="1127.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1254" depart="1128.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1255" depart="1129.50" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1256" depart="1130.40" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1257" depart="1131.30" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1258" depart="1132.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1259" depart="1133.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1260" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1261" depart="1134.90" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1262" depart="1135.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1263" depart="1136.70" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1264" depart="1137.60" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1265" depart="1138.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1266" depart="1139.40" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1267" depart="1140.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1268" depart="1141.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1269" depart="1142.10" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1270" depart="1143.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1271" depart="1143.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1272" depart="1144.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1273" depart="1145.70" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1274" depart="1146.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1275" depart="1147.50" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1276" depart="1148.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1277" depart="1149.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1278" depart="1150.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1279" depart="1151.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1280" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1281" depart="1152.90" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1282" depart="1153.80" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1283" depart="1154.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1284" depart="1155.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1285" depart="1156.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1286" depart="1157.40" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1287" depart="1158.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1288" depart="1159.20" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1289" depart="1160.10" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1290" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1291" depart="1161.90" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1292" depart="1162.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1293" depart="1163.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1294" depart="1164.60" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1295" depart="1165.50" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1296" depart="1166.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1297" depart="1167.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1298" depart="1168.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1299" depart="1169.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1300" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1301" depart="1170.90" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1302" depart="1171.80" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1303" depart="1172.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1304" depart="1173.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1305" depart="1174.50" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1306" depart="1175.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1307" depart="1176.30" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1308" depart="1177.20" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1309" depart="1178.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1310" depart="1179.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1311" depart="1179.90" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1312" depart="1180.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1313" depart="1181.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1314" depart="1182.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1315" depart="1183.50" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1316" depart="1184.40" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1317" depart="1185.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1318" depart="1186.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1319" depart="1187.10" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1320" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1321" depart="1188.90" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1322" depart="1189.80" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1323" depart="1190.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1324" depart="1191.60" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1325" depart="1192.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1326" depart="1193.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1327" depart="1194.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1328" depart="1195.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1329" depart="1196.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1330" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1331" depart="1197.90" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1332" depart="1198.80" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1333" depart="1199.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1334" depart="1200.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1335" depart="1201.50" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1336" depart="1202.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1337" depart="1203.30" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1338" depart="1204.20" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1339" depart="1205.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1340" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1341" depart="1206.90" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1342" depart="1207.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1343" depart="1208.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1344" depart="1209.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1345" depart="1210.50" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1346" depart="1211.40" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1347" depart="1212.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1348" depart="1213.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1349" depart="1214.10" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1350" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1351" depart="1215.90" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1352" depart="1216.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1353" depart="1217.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1354" depart="1218.60" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1355" depart="1219.50" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1356" depart="1220.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1357" depart="1221.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1358" depart="1222.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1359" depart="1223.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1360" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1361" depart="1224.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1362" depart="1225.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1363" depart="1226.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1364" depart="1227.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1365" depart="1228.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1366" depart="1229.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1367" depart="1230.30" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1368" depart="1231.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1369" depart="1232.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1370" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1371" depart="1233.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1372" depart="1234.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1373" depart="1235.70" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1374" depart="1236.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1375" depart="1237.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1376" depart="1238.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1377" depart="1239.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1378" depart="1240.20" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1379" depart="1241.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1380" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1381" depart="1242.90" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1382" depart="1243.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1383" depart="1244.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1384" depart="1245.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1385" depart="1246.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1386" depart="1247.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1387" depart="1248.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1388" depart="1249.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1389" depart="1250.10" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1390" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1391" depart="1251.90" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1392" depart="1252.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1393" depart="1253.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1394" depart="1254.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1395" depart="1255.50" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1396" depart="1256.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1397" depart="1257.30" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1398" depart="1258.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1399" depart="1259.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1400" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1401" depart="1260.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1402" depart="1261.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1403" depart="1262.70" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1404" depart="1263.60" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1405" depart="1264.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1406" depart="1265.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1407" depart="1266.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1408" depart="1267.20" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1409" depart="1268.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1410" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1411" depart="1269.90" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1412" depart="1270.80" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1413" depart="1271.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1414" depart="1272.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1415" depart="1273.50" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1416" depart="1274.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1417" depart="1275.30" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1418" depart="1276.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1419" depart="1277.10" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1420" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1421" depart="1278.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1422" depart="1279.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1423" depart="1280.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1424" depart="1281.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1425" depart="1282.50" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1426" depart="1283.40" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1427" depart="1284.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1428" depart="1285.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1429" depart="1286.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1430" depart="1287.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1431" depart="1287.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1432" depart="1288.80" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1433" depart="1289.70" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1434" depart="1290.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1435" depart="1291.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1436" depart="1292.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1437" depart="1293.30" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1438" depart="1294.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1439" depart="1295.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1440" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1441" depart="1296.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1442" depart="1297.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1443" depart="1298.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1444" depart="1299.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1445" depart="1300.50" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1446" depart="1301.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1447" depart="1302.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1448" depart="1303.20" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1449" depart="1304.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1450" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1451" depart="1305.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1452" depart="1306.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1453" depart="1307.70" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1454" depart="1308.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1455" depart="1309.50" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1456" depart="1310.40" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1457" depart="1311.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1458" depart="1312.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1459" depart="1313.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1460" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1461" depart="1314.90" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1462" depart="1315.80" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1463" depart="1316.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1464" depart="1317.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1465" depart="1318.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1466" depart="1319.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1467" depart="1320.30" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1468" depart="1321.20" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1469" depart="1322.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1470" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1471" depart="1323.90" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1472" depart="1324.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1473" depart="1325.70" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1474" depart="1326.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1475" depart="1327.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1476" depart="1328.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1477" depart="1329.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1478" depart="1330.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1479" depart="1331.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1480" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1481" depart="1332.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1482" depart="1333.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1483" depart="1334.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1484" depart="1335.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1485" depart="1336.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1486" depart="1337.40" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1487" depart="1338.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1488" depart="1339.20" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1489" depart="1340.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1490" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1491" depart="1341.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1492" depart="1342.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1493" depart="1343.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1494" depart="1344.60" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1495" depart="1345.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1496" depart="1346.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1497" depart="1347.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1498" depart="1348.20" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1499" depart="1349.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1500" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1501" depart="1350.90" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1502" depart="1351.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1503" depart="1352.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1504" depart="1353.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1505" depart="1354.50" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1506" depart="1355.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1507" depart="1356.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1508" depart="1357.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1509" depart="1358.10" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1510" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1511" depart="1359.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1512" depart="1360.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1513" depart="1361.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1514" depart="1362.60" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1515" depart="1363.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1516" depart="1364.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1517" depart="1365.30" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1518" depart="1366.20" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1519" depart="1367.10" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1520" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1521" depart="1368.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1522" depart="1369.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1523" depart="1370.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1524" depart="1371.60" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1525" depart="1372.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1526" depart="1373.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1527" depart="1374.30" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1528" depart="1375.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1529" depart="1376.10" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1530" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1531" depart="1377.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1532" depart="1378.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1533" depart="1379.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1534" depart="1380.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1535" depart="1381.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1536" depart="1382.40" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1537" depart="1383.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1538" depart="1384.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1539" depart="1385.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1540" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1541" depart="1386.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1542" depart="1387.80" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1543" depart="1388.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1544" depart="1389.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1545" depart="1390.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1546" depart="1391.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1547" depart="1392.30" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1548" depart="1393.20" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1549" depart="1394.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1550" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1551" depart="1395.90" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1552" depart="1396.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1553" depart="1397.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1554" depart="1398.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1555" depart="1399.50" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1556" depart="1400.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1557" depart="1401.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1558" depart="1402.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1559" depart="1403.10" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1560" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1561" depart="1404.90" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1562" depart="1405.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1563" depart="1406.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1564" depart="1407.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1565" depart="1408.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1566" depart="1409.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1567" depart="1410.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1568" depart="1411.20" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1569" depart="1412.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1570" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1571" depart="1413.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1572" depart="1414.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1573" depart="1415.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1574" depart="1416.60" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1575" depart="1417.50" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1576" depart="1418.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1577" depart="1419.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1578" depart="1420.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1579" depart="1421.10" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1580" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1581" depart="1422.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1582" depart="1423.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1583" depart="1424.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1584" depart="1425.60" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1585" depart="1426.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1586" depart="1427.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1587" depart="1428.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1588" depart="1429.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1589" depart="1430.10" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1590" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1591" depart="1431.90" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1592" depart="1432.80" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1593" depart="1433.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1594" depart="1434.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1595" depart="1435.50" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1596" depart="1436.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1597" depart="1437.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1598" depart="1438.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1599" depart="1439.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1600" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1601" depart="1440.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1602" depart="1441.80" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1603" depart="1442.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1604" depart="1443.60" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1605" depart="1444.50" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1606" depart="1445.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1607" depart="1446.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1608" depart="1447.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1609" depart="1448.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1610" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1611" depart="1449.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1612" depart="1450.80" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1613" depart="1451.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1614" depart="1452.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1615" depart="1453.50" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1616" depart="1454.40" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1617" depart="1455.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1618" depart="1456.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1619" depart="1457.10" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1620" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1621" depart="1458.90" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1622" depart="1459.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1623" depart="1460.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1624" depart="1461.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1625" depart="1462.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1626" depart="1463.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1627" depart="1464.30" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1628" depart="1465.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1629" depart="1466.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1630" depart="1467.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1631" depart="1467.90" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1632" depart="1468.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1633" depart="1469.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1634" depart="1470.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1635" depart="1471.50" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1636" depart="1472.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1637" depart="1473.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1638" depart="1474.20" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1639" depart="1475.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1640" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1641" depart="1476.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1642" depart="1477.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1643" depart="1478.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1644" depart="1479.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1645" depart="1480.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1646" depart="1481.40" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1647" depart="1482.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1648" depart="1483.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1649" depart="1484.10" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1650" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1651" depart="1485.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1652" depart="1486.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1653" depart="1487.70" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1654" depart="1488.60" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1655" depart="1489.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1656" depart="1490.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1657" depart="1491.30" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1658" depart="1492.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1659" depart="1493.10" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1660" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1661" depart="1494.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1662" depart="1495.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1663" depart="1496.70" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1664" depart="1497.60" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1665" depart="1498.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1666" depart="1499.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1667" depart="1500.30" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1668" depart="1501.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1669" depart="1502.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1670" depart="1503.00" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1671" depart="1503.90" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1672" depart="1504.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1673" depart="1505.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1674" depart="1506.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1675" depart="1507.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1676" depart="1508.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1677" depart="1509.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1678" depart="1510.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1679" depart="1511.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1680" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1681" depart="1512.90" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1682" depart="1513.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1683" depart="1514.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1684" depart="1515.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1685" depart="1516.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1686" depart="1517.40" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1687" depart="1518.30" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1688" depart="1519.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1689" depart="1520.10" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1690" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1691" depart="1521.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1692" depart="1522.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1693" depart="1523.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1694" depart="1524.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1695" depart="1525.50" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1696" depart="1526.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1697" depart="1527.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1698" depart="1528.20" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1699" depart="1529.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1700" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1701" depart="1530.90" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1702" depart="1531.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1703" depart="1532.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1704" depart="1533.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1705" depart="1534.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1706" depart="1535.40" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1707" depart="1536.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1708" depart="1537.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1709" depart="1538.10" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1710" depart="1539.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1711" depart="1539.90" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1712" depart="1540.80" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1713" depart="1541.70" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1714" depart="1542.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1715" depart="1543.50" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1716" depart="1544.40" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1717" depart="1545.30" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1718" depart="1546.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1719" depart="1547.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1720" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1721" depart="1548.90" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1722" depart="1549.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1723" depart="1550.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1724" depart="1551.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1725" depart="1552.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1726" depart="1553.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1727" depart="1554.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1728" depart="1555.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1729" depart="1556.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1730" depart="1557.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1731" depart="1557.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1732" depart="1558.80" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1733" depart="1559.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1734" depart="1560.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1735" depart="1561.50" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1736" depart="1562.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1737" depart="1563.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1738" depart="1564.20" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1739" depart="1565.10" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1740" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1741" depart="1566.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1742" depart="1567.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1743" depart="1568.70" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1744" depart="1569.60" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1745" depart="1570.50" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1746" depart="1571.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1747" depart="1572.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1748" depart="1573.20" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1749" depart="1574.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1750" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1751" depart="1575.90" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1752" depart="1576.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1753" depart="1577.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1754" depart="1578.60" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1755" depart="1579.50" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1756" depart="1580.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1757" depart="1581.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1758" depart="1582.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1759" depart="1583.10" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1760" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1761" depart="1584.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1762" depart="1585.80" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1763" depart="1586.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1764" depart="1587.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1765" depart="1588.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1766" depart="1589.40" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1767" depart="1590.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1768" depart="1591.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1769" depart="1592.10" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1770" depart="1593.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1771" depart="1593.90" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1772" depart="1594.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1773" depart="1595.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1774" depart="1596.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1775" depart="1597.50" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1776" depart="1598.40" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1777" depart="1599.30" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1778" depart="1600.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1779" depart="1601.10" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1780" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1781" depart="1602.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1782" depart="1603.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1783" depart="1604.70" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1784" depart="1605.60" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1785" depart="1606.50" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1786" depart="1607.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1787" depart="1608.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1788" depart="1609.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1789" depart="1610.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1790" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1791" depart="1611.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1792" depart="1612.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1793" depart="1613.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1794" depart="1614.60" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1795" depart="1615.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1796" depart="1616.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1797" depart="1617.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1798" depart="1618.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1799" depart="1619.10" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1800" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1801" depart="1620.90" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1802" depart="1621.80" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1803" depart="1622.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1804" depart="1623.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1805" depart="1624.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1806" depart="1625.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1807" depart="1626.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1808" depart="1627.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1809" depart="1628.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1810" depart="1629.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1811" depart="1629.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1812" depart="1630.80" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1813" depart="1631.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1814" depart="1632.60" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1815" depart="1633.50" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1816" depart="1634.40" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1817" depart="1635.30" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1818" depart="1636.20" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1819" depart="1637.10" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1820" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1821" depart="1638.90" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1822" depart="1639.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1823" depart="1640.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1824" depart="1641.60" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1825" depart="1642.50" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1826" depart="1643.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1827" depart="1644.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1828" depart="1645.20" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1829" depart="1646.10" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1830" depart="1647.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1831" depart="1647.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1832" depart="1648.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1833" depart="1649.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1834" depart="1650.60" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1835" depart="1651.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1836" depart="1652.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1837" depart="1653.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1838" depart="1654.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1839" depart="1655.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1840" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1841" depart="1656.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1842" depart="1657.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1843" depart="1658.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1844" depart="1659.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1845" depart="1660.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1846" depart="1661.40" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1847" depart="1662.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1848" depart="1663.20" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1849" depart="1664.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1850" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1851" depart="1665.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1852" depart="1666.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1853" depart="1667.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1854" depart="1668.60" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1855" depart="1669.50" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1856" depart="1670.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1857" depart="1671.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1858" depart="1672.20" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1859" depart="1673.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1860" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1861" depart="1674.90" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1862" depart="1675.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1863" depart="1676.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1864" depart="1677.60" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1865" depart="1678.50" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1866" depart="1679.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1867" depart="1680.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1868" depart="1681.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1869" depart="1682.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1870" depart="1683.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1871" depart="1683.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1872" depart="1684.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1873" depart="1685.70" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1874" depart="1686.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1875" depart="1687.50" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1876" depart="1688.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1877" depart="1689.30" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1878" depart="1690.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1879" depart="1691.10" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1880" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1881" depart="1692.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1882" depart="1693.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1883" depart="1694.70" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1884" depart="1695.60" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1885" depart="1696.50" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1886" depart="1697.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1887" depart="1698.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1888" depart="1699.20" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1889" depart="1700.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1890" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1891" depart="1701.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1892" depart="1702.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1893" depart="1703.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1894" depart="1704.60" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1895" depart="1705.50" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1896" depart="1706.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1897" depart="1707.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1898" depart="1708.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1899" depart="1709.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1900" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1901" depart="1710.90" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1902" depart="1711.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1903" depart="1712.70" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1904" depart="1713.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1905" depart="1714.50" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1906" depart="1715.40" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1907" depart="1716.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1908" depart="1717.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1909" depart="1718.10" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1910" depart="1719.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1911" depart="1719.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1912" depart="1720.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1913" depart="1721.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1914" depart="1722.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1915" depart="1723.50" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1916" depart="1724.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1917" depart="1725.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1918" depart="1726.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1919" depart="1727.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1920" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1921" depart="1728.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1922" depart="1729.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1923" depart="1730.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1924" depart="1731.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1925" depart="1732.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1926" depart="1733.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1927" depart="1734.30" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1928" depart="1735.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1929" depart="1736.10" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1930" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1931" depart="1737.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1932" depart="1738.80" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1933" depart="1739.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1934" depart="1740.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1935" depart="1741.50" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1936" depart="1742.40" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1937" depart="1743.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1938" depart="1744.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1939" depart="1745.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1940" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1941" depart="1746.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1942" depart="1747.80" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1943" depart="1748.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1944" depart="1749.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1945" depart="1750.50" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1946" depart="1751.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1947" depart="1752.30" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1948" depart="1753.20" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1949" depart="1754.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1950" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1951" depart="1755.90" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1952" depart="1756.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1953" depart="1757.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1954" depart="1758.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1955" depart="1759.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1956" depart="1760.40" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1957" depart="1761.30" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1958" depart="1762.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1959" depart="1763.10" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1960" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1961" depart="1764.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1962" depart="1765.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1963" depart="1766.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1964" depart="1767.60" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1965" depart="1768.50" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1966" depart="1769.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1967" depart="1770.30" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1968" depart="1771.20" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1969" depart="1772.10" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1970" depart="1773.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1971" depart="1773.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1972" depart="1774.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1973" depart="1775.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1974" depart="1776.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1975" depart="1777.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1976" depart="1778.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1977" depart="1779.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1978" depart="1780.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1979" depart="1781.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1980" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1981" depart="1782.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1982" depart="1783.80" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1983" depart="1784.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1984" depart="1785.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1985" depart="1786.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1986" depart="1787.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1987" depart="1788.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1988" depart="1789.20" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1989" depart="1790.10" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1990" depart="1791.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1991" depart="1791.90" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1992" depart="1792.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1993" depart="1793.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1994" depart="1794.60" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1995" depart="1795.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1996" depart="1796.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1997" depart="1797.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1998" depart="1798.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_1999" depart="1799.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2000" depart="1800.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2001" depart="1800.90" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2002" depart="1801.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2003" depart="1802.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2004" depart="1803.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2005" depart="1804.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2006" depart="1805.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2007" depart="1806.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2008" depart="1807.20" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2009" depart="1808.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2010" depart="1809.00" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2011" depart="1809.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2012" depart="1810.80" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2013" depart="1811.70" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2014" depart="1812.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2015" depart="1813.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2016" depart="1814.40" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2017" depart="1815.30" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2018" depart="1816.20" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2019" depart="1817.10" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2020" depart="1818.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2021" depart="1818.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2022" depart="1819.80" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2023" depart="1820.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2024" depart="1821.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2025" depart="1822.50" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2026" depart="1823.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2027" depart="1824.30" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2028" depart="1825.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2029" depart="1826.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2030" depart="1827.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2031" depart="1827.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2032" depart="1828.80" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2033" depart="1829.70" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2034" depart="1830.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2035" depart="1831.50" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2036" depart="1832.40" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2037" depart="1833.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2038" depart="1834.20" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2039" depart="1835.10" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2040" depart="1836.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2041" depart="1836.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2042" depart="1837.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2043" depart="1838.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2044" depart="1839.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2045" depart="1840.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2046" depart="1841.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2047" depart="1842.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2048" depart="1843.20" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2049" depart="1844.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2050" depart="1845.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2051" depart="1845.90" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2052" depart="1846.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2053" depart="1847.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2054" depart="1848.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2055" depart="1849.50" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2056" depart="1850.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2057" depart="1851.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2058" depart="1852.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2059" depart="1853.10" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2060" depart="1854.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2061" depart="1854.90" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2062" depart="1855.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2063" depart="1856.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2064" depart="1857.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2065" depart="1858.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2066" depart="1859.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2067" depart="1860.30" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2068" depart="1861.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2069" depart="1862.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2070" depart="1863.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2071" depart="1863.90" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2072" depart="1864.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2073" depart="1865.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2074" depart="1866.60" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2075" depart="1867.50" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2076" depart="1868.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2077" depart="1869.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2078" depart="1870.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2079" depart="1871.10" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2080" depart="1872.00" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2081" depart="1872.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2082" depart="1873.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2083" depart="1874.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2084" depart="1875.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2085" depart="1876.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2086" depart="1877.40" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2087" depart="1878.30" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2088" depart="1879.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2089" depart="1880.10" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2090" depart="1881.00" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2091" depart="1881.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2092" depart="1882.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2093" depart="1883.70" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2094" depart="1884.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2095" depart="1885.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2096" depart="1886.40" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2097" depart="1887.30" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2098" depart="1888.20" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2099" depart="1889.10" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2100" depart="1890.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2101" depart="1890.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2102" depart="1891.80" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2103" depart="1892.70" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2104" depart="1893.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2105" depart="1894.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2106" depart="1895.40" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2107" depart="1896.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2108" depart="1897.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2109" depart="1898.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2110" depart="1899.00" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2111" depart="1899.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2112" depart="1900.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2113" depart="1901.70" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2114" depart="1902.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2115" depart="1903.50" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2116" depart="1904.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2117" depart="1905.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2118" depart="1906.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2119" depart="1907.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2120" depart="1908.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2121" depart="1908.90" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2122" depart="1909.80" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2123" depart="1910.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2124" depart="1911.60" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2125" depart="1912.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2126" depart="1913.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2127" depart="1914.30" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2128" depart="1915.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2129" depart="1916.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2130" depart="1917.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2131" depart="1917.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2132" depart="1918.80" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2133" depart="1919.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2134" depart="1920.60" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2135" depart="1921.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2136" depart="1922.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2137" depart="1923.30" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2138" depart="1924.20" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2139" depart="1925.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2140" depart="1926.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2141" depart="1926.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2142" depart="1927.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2143" depart="1928.70" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2144" depart="1929.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2145" depart="1930.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2146" depart="1931.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2147" depart="1932.30" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2148" depart="1933.20" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2149" depart="1934.10" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2150" depart="1935.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2151" depart="1935.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2152" depart="1936.80" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2153" depart="1937.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2154" depart="1938.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2155" depart="1939.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2156" depart="1940.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2157" depart="1941.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2158" depart="1942.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2159" depart="1943.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2160" depart="1944.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2161" depart="1944.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2162" depart="1945.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2163" depart="1946.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2164" depart="1947.60" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2165" depart="1948.50" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2166" depart="1949.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2167" depart="1950.30" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2168" depart="1951.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2169" depart="1952.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2170" depart="1953.00" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2171" depart="1953.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2172" depart="1954.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2173" depart="1955.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2174" depart="1956.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2175" depart="1957.50" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2176" depart="1958.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2177" depart="1959.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2178" depart="1960.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2179" depart="1961.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2180" depart="1962.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2181" depart="1962.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2182" depart="1963.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2183" depart="1964.70" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2184" depart="1965.60" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2185" depart="1966.50" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2186" depart="1967.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2187" depart="1968.30" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2188" depart="1969.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2189" depart="1970.10" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2190" depart="1971.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2191" depart="1971.90" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2192" depart="1972.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2193" depart="1973.70" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2194" depart="1974.60" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2195" depart="1975.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2196" depart="1976.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2197" depart="1977.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2198" depart="1978.20" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2199" depart="1979.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2200" depart="1980.00" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2201" depart="1980.90" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2202" depart="1981.80" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2203" depart="1982.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2204" depart="1983.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2205" depart="1984.50" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2206" depart="1985.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2207" depart="1986.30" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2208" depart="1987.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2209" depart="1988.10" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2210" depart="1989.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2211" depart="1989.90" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2212" depart="1990.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2213" depart="1991.70" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2214" depart="1992.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2215" depart="1993.50" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2216" depart="1994.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2217" depart="1995.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2218" depart="1996.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2219" depart="1997.10" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2220" depart="1998.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2221" depart="1998.90" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2222" depart="1999.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2223" depart="2000.70" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2224" depart="2001.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2225" depart="2002.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2226" depart="2003.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2227" depart="2004.30" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2228" depart="2005.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2229" depart="2006.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2230" depart="2007.00" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2231" depart="2007.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2232" depart="2008.80" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2233" depart="2009.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2234" depart="2010.60" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2235" depart="2011.50" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2236" depart="2012.40" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2237" depart="2013.30" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2238" depart="2014.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2239" depart="2015.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2240" depart="2016.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2241" depart="2016.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2242" depart="2017.80" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2243" depart="2018.70" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2244" depart="2019.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2245" depart="2020.50" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2246" depart="2021.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2247" depart="2022.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2248" depart="2023.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2249" depart="2024.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2250" depart="2025.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2251" depart="2025.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2252" depart="2026.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2253" depart="2027.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2254" depart="2028.60" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2255" depart="2029.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2256" depart="2030.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2257" depart="2031.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2258" depart="2032.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2259" depart="2033.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2260" depart="2034.00" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2261" depart="2034.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2262" depart="2035.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2263" depart="2036.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2264" depart="2037.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2265" depart="2038.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2266" depart="2039.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2267" depart="2040.30" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2268" depart="2041.20" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2269" depart="2042.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2270" depart="2043.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2271" depart="2043.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2272" depart="2044.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2273" depart="2045.70" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2274" depart="2046.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2275" depart="2047.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2276" depart="2048.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2277" depart="2049.30" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2278" depart="2050.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2279" depart="2051.10" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2280" depart="2052.00" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2281" depart="2052.90" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2282" depart="2053.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2283" depart="2054.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2284" depart="2055.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2285" depart="2056.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2286" depart="2057.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2287" depart="2058.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2288" depart="2059.20" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2289" depart="2060.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2290" depart="2061.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2291" depart="2061.90" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2292" depart="2062.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2293" depart="2063.70" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2294" depart="2064.60" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2295" depart="2065.50" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2296" depart="2066.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2297" depart="2067.30" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2298" depart="2068.20" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2299" depart="2069.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2300" depart="2070.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2301" depart="2070.90" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2302" depart="2071.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2303" depart="2072.70" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2304" depart="2073.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2305" depart="2074.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2306" depart="2075.40" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2307" depart="2076.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2308" depart="2077.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2309" depart="2078.10" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2310" depart="2079.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2311" depart="2079.90" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2312" depart="2080.80" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2313" depart="2081.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2314" depart="2082.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2315" depart="2083.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2316" depart="2084.40" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2317" depart="2085.30" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2318" depart="2086.20" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2319" depart="2087.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2320" depart="2088.00" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2321" depart="2088.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2322" depart="2089.80" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2323" depart="2090.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2324" depart="2091.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2325" depart="2092.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2326" depart="2093.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2327" depart="2094.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2328" depart="2095.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2329" depart="2096.10" departLane="best" departSpeed="max">
        <route edges="C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2330" depart="2097.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2331" depart="2097.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2332" depart="2098.80" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2333" depart="2099.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2334" depart="2100.60" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2335" depart="2101.50" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2336" depart="2102.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2337" depart="2103.30" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2338" depart="2104.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2339" depart="2105.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2340" depart="2106.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2341" depart="2106.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2342" depart="2107.80" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2343" depart="2108.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2344" depart="2109.60" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2345" depart="2110.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2346" depart="2111.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2347" depart="2112.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2348" depart="2113.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2349" depart="2114.10" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2350" depart="2115.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2351" depart="2115.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2352" depart="2116.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2353" depart="2117.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2354" depart="2118.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2355" depart="2119.50" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2356" depart="2120.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2357" depart="2121.30" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2358" depart="2122.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2359" depart="2123.10" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2360" depart="2124.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2361" depart="2124.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2362" depart="2125.80" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2363" depart="2126.70" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2364" depart="2127.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2365" depart="2128.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2366" depart="2129.40" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2367" depart="2130.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2368" depart="2131.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2369" depart="2132.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2370" depart="2133.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2371" depart="2133.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2372" depart="2134.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2373" depart="2135.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2374" depart="2136.60" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2375" depart="2137.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2376" depart="2138.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2377" depart="2139.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2378" depart="2140.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2379" depart="2141.10" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2380" depart="2142.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2381" depart="2142.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2382" depart="2143.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2383" depart="2144.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2384" depart="2145.60" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2385" depart="2146.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2386" depart="2147.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2387" depart="2148.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2388" depart="2149.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2389" depart="2150.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2390" depart="2151.00" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2391" depart="2151.90" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2392" depart="2152.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2393" depart="2153.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2394" depart="2154.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2395" depart="2155.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2396" depart="2156.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2397" depart="2157.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2398" depart="2158.20" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2399" depart="2159.10" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2400" depart="2160.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2401" depart="2160.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2402" depart="2161.80" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2403" depart="2162.70" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2404" depart="2163.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2405" depart="2164.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2406" depart="2165.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2407" depart="2166.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2408" depart="2167.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2409" depart="2168.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2410" depart="2169.00" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2411" depart="2169.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2412" depart="2170.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2413" depart="2171.70" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2414" depart="2172.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2415" depart="2173.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2416" depart="2174.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2417" depart="2175.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2418" depart="2176.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2419" depart="2177.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2420" depart="2178.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2421" depart="2178.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2422" depart="2179.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2423" depart="2180.70" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2424" depart="2181.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2425" depart="2182.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2426" depart="2183.40" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2427" depart="2184.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2428" depart="2185.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2429" depart="2186.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2430" depart="2187.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2431" depart="2187.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2432" depart="2188.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2433" depart="2189.70" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2434" depart="2190.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2435" depart="2191.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2436" depart="2192.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2437" depart="2193.30" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2438" depart="2194.20" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2439" depart="2195.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2440" depart="2196.00" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2441" depart="2196.90" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2442" depart="2197.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2443" depart="2198.70" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2444" depart="2199.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2445" depart="2200.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2446" depart="2201.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2447" depart="2202.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2448" depart="2203.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2449" depart="2204.10" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2450" depart="2205.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2451" depart="2205.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2452" depart="2206.80" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2453" depart="2207.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2454" depart="2208.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2455" depart="2209.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2456" depart="2210.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2457" depart="2211.30" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2458" depart="2212.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2459" depart="2213.10" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2460" depart="2214.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2461" depart="2214.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2462" depart="2215.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2463" depart="2216.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2464" depart="2217.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2465" depart="2218.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2466" depart="2219.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2467" depart="2220.30" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2468" depart="2221.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2469" depart="2222.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2470" depart="2223.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2471" depart="2223.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2472" depart="2224.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2473" depart="2225.70" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2474" depart="2226.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2475" depart="2227.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2476" depart="2228.40" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2477" depart="2229.30" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2478" depart="2230.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2479" depart="2231.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2480" depart="2232.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2481" depart="2232.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2482" depart="2233.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2483" depart="2234.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2484" depart="2235.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2485" depart="2236.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2486" depart="2237.40" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2487" depart="2238.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2488" depart="2239.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2489" depart="2240.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2490" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2491" depart="2241.90" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2492" depart="2242.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2493" depart="2243.70" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2494" depart="2244.60" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2495" depart="2245.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2496" depart="2246.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2497" depart="2247.30" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2498" depart="2248.20" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2499" depart="2249.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2500" depart="2250.00" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2501" depart="2250.90" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2502" depart="2251.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2503" depart="2252.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2504" depart="2253.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2505" depart="2254.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2506" depart="2255.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2507" depart="2256.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2508" depart="2257.20" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2509" depart="2258.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2510" depart="2259.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2511" depart="2259.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2512" depart="2260.80" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2513" depart="2261.70" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2514" depart="2262.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2515" depart="2263.50" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2516" depart="2264.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2517" depart="2265.30" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2518" depart="2266.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2519" depart="2267.10" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2520" depart="2268.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2521" depart="2268.90" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2522" depart="2269.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2523" depart="2270.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2524" depart="2271.60" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2525" depart="2272.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2526" depart="2273.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2527" depart="2274.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2528" depart="2275.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2529" depart="2276.10" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2530" depart="2277.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2531" depart="2277.90" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2532" depart="2278.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2533" depart="2279.70" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2534" depart="2280.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2535" depart="2281.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2536" depart="2282.40" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2537" depart="2283.30" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2538" depart="2284.20" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2539" depart="2285.10" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2540" depart="2286.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2541" depart="2286.90" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2542" depart="2287.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2543" depart="2288.70" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2544" depart="2289.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2545" depart="2290.50" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2546" depart="2291.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2547" depart="2292.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2548" depart="2293.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2549" depart="2294.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2550" depart="2295.00" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2551" depart="2295.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2552" depart="2296.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2553" depart="2297.70" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2554" depart="2298.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2555" depart="2299.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2556" depart="2300.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2557" depart="2301.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2558" depart="2302.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2559" depart="2303.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2560" depart="2304.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2561" depart="2304.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2562" depart="2305.80" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2563" depart="2306.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2564" depart="2307.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2565" depart="2308.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2566" depart="2309.40" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2567" depart="2310.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2568" depart="2311.20" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2569" depart="2312.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2570" depart="2313.00" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2571" depart="2313.90" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2572" depart="2314.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2573" depart="2315.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2574" depart="2316.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2575" depart="2317.50" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2576" depart="2318.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2577" depart="2319.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2578" depart="2320.20" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2579" depart="2321.10" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2580" depart="2322.00" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2581" depart="2322.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2582" depart="2323.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2583" depart="2324.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2584" depart="2325.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2585" depart="2326.50" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2586" depart="2327.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2587" depart="2328.30" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2588" depart="2329.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2589" depart="2330.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2590" depart="2331.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2591" depart="2331.90" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2592" depart="2332.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2593" depart="2333.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2594" depart="2334.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2595" depart="2335.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2596" depart="2336.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2597" depart="2337.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2598" depart="2338.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2599" depart="2339.10" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2600" depart="2340.00" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2601" depart="2340.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2602" depart="2341.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2603" depart="2342.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2604" depart="2343.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2605" depart="2344.50" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2606" depart="2345.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2607" depart="2346.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2608" depart="2347.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2609" depart="2348.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2610" depart="2349.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2611" depart="2349.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2612" depart="2350.80" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2613" depart="2351.70" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2614" depart="2352.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2615" depart="2353.50" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2616" depart="2354.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2617" depart="2355.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2618" depart="2356.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2619" depart="2357.10" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2620" depart="2358.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2621" depart="2358.90" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2622" depart="2359.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2623" depart="2360.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2624" depart="2361.60" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2625" depart="2362.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2626" depart="2363.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2627" depart="2364.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2628" depart="2365.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2629" depart="2366.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2630" depart="2367.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2631" depart="2367.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2632" depart="2368.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2633" depart="2369.70" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2634" depart="2370.60" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2635" depart="2371.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2636" depart="2372.40" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2637" depart="2373.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2638" depart="2374.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2639" depart="2375.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2640" depart="2376.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2641" depart="2376.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2642" depart="2377.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2643" depart="2378.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2644" depart="2379.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2645" depart="2380.50" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2646" depart="2381.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2647" depart="2382.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2648" depart="2383.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2649" depart="2384.10" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2650" depart="2385.00" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2651" depart="2385.90" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2652" depart="2386.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2653" depart="2387.70" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2654" depart="2388.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2655" depart="2389.50" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2656" depart="2390.40" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2657" depart="2391.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2658" depart="2392.20" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2659" depart="2393.10" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2660" depart="2394.00" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2661" depart="2394.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2662" depart="2395.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2663" depart="2396.70" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2664" depart="2397.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2665" depart="2398.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2666" depart="2399.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2667" depart="2400.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2668" depart="2401.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2669" depart="2402.10" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2670" depart="2403.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2671" depart="2403.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2672" depart="2404.80" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2673" depart="2405.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2674" depart="2406.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2675" depart="2407.50" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2676" depart="2408.40" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2677" depart="2409.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2678" depart="2410.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2679" depart="2411.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2680" depart="2412.00" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2681" depart="2412.90" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2682" depart="2413.80" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2683" depart="2414.70" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0C1 C0C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2684" depart="2415.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2685" depart="2416.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2686" depart="2417.40" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2687" depart="2418.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2688" depart="2419.20" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2689" depart="2420.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2690" depart="2421.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2691" depart="2421.90" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2692" depart="2422.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2693" depart="2423.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2694" depart="2424.60" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2695" depart="2425.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2696" depart="2426.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2697" depart="2427.30" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2698" depart="2428.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2699" depart="2429.10" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2700" depart="2430.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2701" depart="2430.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2702" depart="2431.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2703" depart="2432.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2704" depart="2433.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2705" depart="2434.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2706" depart="2435.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2707" depart="2436.30" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2708" depart="2437.20" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2709" depart="2438.10" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2710" depart="2439.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2711" depart="2439.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2712" depart="2440.80" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2713" depart="2441.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2714" depart="2442.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2715" depart="2443.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2716" depart="2444.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2717" depart="2445.30" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2718" depart="2446.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2719" depart="2447.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2720" depart="2448.00" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2721" depart="2448.90" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2722" depart="2449.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2723" depart="2450.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2724" depart="2451.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2725" depart="2452.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2726" depart="2453.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2727" depart="2454.30" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2728" depart="2455.20" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2729" depart="2456.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2730" depart="2457.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2731" depart="2457.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2732" depart="2458.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2733" depart="2459.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2734" depart="2460.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2735" depart="2461.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2736" depart="2462.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2737" depart="2463.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2738" depart="2464.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2739" depart="2465.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2740" depart="2466.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2741" depart="2466.90" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2742" depart="2467.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2743" depart="2468.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2744" depart="2469.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2745" depart="2470.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2746" depart="2471.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2747" depart="2472.30" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2748" depart="2473.20" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2749" depart="2474.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2750" depart="2475.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2751" depart="2475.90" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2752" depart="2476.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2753" depart="2477.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2754" depart="2478.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2755" depart="2479.50" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2756" depart="2480.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2757" depart="2481.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2758" depart="2482.20" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2759" depart="2483.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2760" depart="2484.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2761" depart="2484.90" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2762" depart="2485.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2763" depart="2486.70" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2764" depart="2487.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2765" depart="2488.50" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2766" depart="2489.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2767" depart="2490.30" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2768" depart="2491.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2769" depart="2492.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2770" depart="2493.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2771" depart="2493.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2772" depart="2494.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2773" depart="2495.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2774" depart="2496.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2775" depart="2497.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2776" depart="2498.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2777" depart="2499.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2778" depart="2500.20" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2779" depart="2501.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2780" depart="2502.00" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2781" depart="2502.90" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2782" depart="2503.80" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2783" depart="2504.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2784" depart="2505.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2785" depart="2506.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2786" depart="2507.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2787" depart="2508.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2788" depart="2509.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2789" depart="2510.10" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2790" depart="2511.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2791" depart="2511.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2792" depart="2512.80" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2793" depart="2513.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2794" depart="2514.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2795" depart="2515.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2796" depart="2516.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2797" depart="2517.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2798" depart="2518.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2799" depart="2519.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2800" depart="2520.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2801" depart="2520.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2802" depart="2521.80" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2803" depart="2522.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2804" depart="2523.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2805" depart="2524.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2806" depart="2525.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2807" depart="2526.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2808" depart="2527.20" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2809" depart="2528.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2810" depart="2529.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2811" depart="2529.90" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2812" depart="2530.80" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2813" depart="2531.70" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2814" depart="2532.60" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2815" depart="2533.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2816" depart="2534.40" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2817" depart="2535.30" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2818" depart="2536.20" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2819" depart="2537.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2820" depart="2538.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2821" depart="2538.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2822" depart="2539.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2823" depart="2540.70" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2824" depart="2541.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2825" depart="2542.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2826" depart="2543.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2827" depart="2544.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2828" depart="2545.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2829" depart="2546.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2830" depart="2547.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2831" depart="2547.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2832" depart="2548.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2833" depart="2549.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2834" depart="2550.60" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2835" depart="2551.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2836" depart="2552.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2837" depart="2553.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2838" depart="2554.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2839" depart="2555.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2840" depart="2556.00" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2841" depart="2556.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2842" depart="2557.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2843" depart="2558.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2844" depart="2559.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2845" depart="2560.50" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2846" depart="2561.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2847" depart="2562.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2848" depart="2563.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2849" depart="2564.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2850" depart="2565.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2851" depart="2565.90" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2852" depart="2566.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2853" depart="2567.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2854" depart="2568.60" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2855" depart="2569.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2856" depart="2570.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2857" depart="2571.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2858" depart="2572.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2859" depart="2573.10" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2860" depart="2574.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2861" depart="2574.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2862" depart="2575.80" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2863" depart="2576.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2864" depart="2577.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2865" depart="2578.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2866" depart="2579.40" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2867" depart="2580.30" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2868" depart="2581.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2869" depart="2582.10" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2870" depart="2583.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2871" depart="2583.90" departLane="best" departSpeed="max">
        <route edges="left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2872" depart="2584.80" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2873" depart="2585.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2874" depart="2586.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2875" depart="2587.50" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2876" depart="2588.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2877" depart="2589.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2878" depart="2590.20" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2879" depart="2591.10" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2880" depart="2592.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2881" depart="2592.90" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2882" depart="2593.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2883" depart="2594.70" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2884" depart="2595.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2885" depart="2596.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2886" depart="2597.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2887" depart="2598.30" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2888" depart="2599.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2889" depart="2600.10" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2890" depart="2601.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2891" depart="2601.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2892" depart="2602.80" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2893" depart="2603.70" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2894" depart="2604.60" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2895" depart="2605.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2896" depart="2606.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2897" depart="2607.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2898" depart="2608.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2899" depart="2609.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2900" depart="2610.00" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2901" depart="2610.90" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2902" depart="2611.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2903" depart="2612.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2904" depart="2613.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2905" depart="2614.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2906" depart="2615.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2907" depart="2616.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2908" depart="2617.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2909" depart="2618.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2910" depart="2619.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2911" depart="2619.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2912" depart="2620.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2913" depart="2621.70" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2914" depart="2622.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2915" depart="2623.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2916" depart="2624.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2917" depart="2625.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2918" depart="2626.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2919" depart="2627.10" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2920" depart="2628.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2921" depart="2628.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2922" depart="2629.80" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2923" depart="2630.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2924" depart="2631.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2925" depart="2632.50" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2926" depart="2633.40" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2927" depart="2634.30" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2928" depart="2635.20" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2929" depart="2636.10" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2930" depart="2637.00" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2931" depart="2637.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2932" depart="2638.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2933" depart="2639.70" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2934" depart="2640.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2935" depart="2641.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2936" depart="2642.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2937" depart="2643.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2938" depart="2644.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2939" depart="2645.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2940" depart="2646.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2941" depart="2646.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2942" depart="2647.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2943" depart="2648.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2944" depart="2649.60" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2945" depart="2650.50" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2946" depart="2651.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2947" depart="2652.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2948" depart="2653.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2949" depart="2654.10" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2950" depart="2655.00" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2951" depart="2655.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2952" depart="2656.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2953" depart="2657.70" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2954" depart="2658.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2955" depart="2659.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2956" depart="2660.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2957" depart="2661.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2958" depart="2662.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2959" depart="2663.10" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2960" depart="2664.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2961" depart="2664.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2962" depart="2665.80" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2963" depart="2666.70" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2964" depart="2667.60" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2965" depart="2668.50" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2966" depart="2669.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2967" depart="2670.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2968" depart="2671.20" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2969" depart="2672.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2970" depart="2673.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2971" depart="2673.90" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2972" depart="2674.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2973" depart="2675.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2974" depart="2676.60" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2975" depart="2677.50" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2976" depart="2678.40" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2977" depart="2679.30" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2978" depart="2680.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2979" depart="2681.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2980" depart="2682.00" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2981" depart="2682.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2982" depart="2683.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2983" depart="2684.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2984" depart="2685.60" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2985" depart="2686.50" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2986" depart="2687.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2987" depart="2688.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2988" depart="2689.20" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2989" depart="2690.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2990" depart="2691.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2991" depart="2691.90" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2992" depart="2692.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2993" depart="2693.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2994" depart="2694.60" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2995" depart="2695.50" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2996" depart="2696.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2997" depart="2697.30" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2998" depart="2698.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_2999" depart="2699.10" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3000" depart="2700.00" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3001" depart="2700.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3002" depart="2701.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3003" depart="2702.70" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3004" depart="2703.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3005" depart="2704.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3006" depart="2705.40" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3007" depart="2706.30" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3008" depart="2707.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3009" depart="2708.10" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3010" depart="2709.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3011" depart="2709.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3012" depart="2710.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3013" depart="2711.70" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3014" depart="2712.60" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3015" depart="2713.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3016" depart="2714.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3017" depart="2715.30" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3018" depart="2716.20" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3019" depart="2717.10" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3020" depart="2718.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3021" depart="2718.90" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3022" depart="2719.80" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3023" depart="2720.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3024" depart="2721.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3025" depart="2722.50" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3026" depart="2723.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3027" depart="2724.30" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3028" depart="2725.20" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3029" depart="2726.10" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3030" depart="2727.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3031" depart="2727.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3032" depart="2728.80" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3033" depart="2729.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3034" depart="2730.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3035" depart="2731.50" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3036" depart="2732.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3037" depart="2733.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3038" depart="2734.20" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3039" depart="2735.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3040" depart="2736.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3041" depart="2736.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3042" depart="2737.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3043" depart="2738.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3044" depart="2739.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3045" depart="2740.50" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3046" depart="2741.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3047" depart="2742.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3048" depart="2743.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3049" depart="2744.10" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3050" depart="2745.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3051" depart="2745.90" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3052" depart="2746.80" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3053" depart="2747.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3054" depart="2748.60" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3055" depart="2749.50" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3056" depart="2750.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3057" depart="2751.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3058" depart="2752.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3059" depart="2753.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3060" depart="2754.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3061" depart="2754.90" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3062" depart="2755.80" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3063" depart="2756.70" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3064" depart="2757.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3065" depart="2758.50" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3066" depart="2759.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3067" depart="2760.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3068" depart="2761.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3069" depart="2762.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3070" depart="2763.00" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3071" depart="2763.90" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3072" depart="2764.80" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3073" depart="2765.70" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3074" depart="2766.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3075" depart="2767.50" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3076" depart="2768.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3077" depart="2769.30" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3078" depart="2770.20" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3079" depart="2771.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3080" depart="2772.00" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3081" depart="2772.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3082" depart="2773.80" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3083" depart="2774.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3084" depart="2775.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3085" depart="2776.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3086" depart="2777.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3087" depart="2778.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3088" depart="2779.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3089" depart="2780.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3090" depart="2781.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3091" depart="2781.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3092" depart="2782.80" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3093" depart="2783.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3094" depart="2784.60" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3095" depart="2785.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3096" depart="2786.40" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3097" depart="2787.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3098" depart="2788.20" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3099" depart="2789.10" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3100" depart="2790.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3101" depart="2790.90" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3102" depart="2791.80" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3103" depart="2792.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3104" depart="2793.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3105" depart="2794.50" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3106" depart="2795.40" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3107" depart="2796.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3108" depart="2797.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3109" depart="2798.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3110" depart="2799.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3111" depart="2799.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3112" depart="2800.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3113" depart="2801.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3114" depart="2802.60" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3115" depart="2803.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3116" depart="2804.40" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3117" depart="2805.30" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3118" depart="2806.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3119" depart="2807.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3120" depart="2808.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3121" depart="2808.90" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3122" depart="2809.80" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3123" depart="2810.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3124" depart="2811.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3125" depart="2812.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3126" depart="2813.40" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3127" depart="2814.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3128" depart="2815.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3129" depart="2816.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3130" depart="2817.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3131" depart="2817.90" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3132" depart="2818.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3133" depart="2819.70" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3134" depart="2820.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3135" depart="2821.50" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3136" depart="2822.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3137" depart="2823.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3138" depart="2824.20" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3139" depart="2825.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3140" depart="2826.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3141" depart="2826.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3142" depart="2827.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3143" depart="2828.70" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3144" depart="2829.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3145" depart="2830.50" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3146" depart="2831.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3147" depart="2832.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3148" depart="2833.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3149" depart="2834.10" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3150" depart="2835.00" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3151" depart="2835.90" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3152" depart="2836.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3153" depart="2837.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3154" depart="2838.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3155" depart="2839.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3156" depart="2840.40" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3157" depart="2841.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3158" depart="2842.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3159" depart="2843.10" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3160" depart="2844.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3161" depart="2844.90" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3162" depart="2845.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3163" depart="2846.70" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3164" depart="2847.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3165" depart="2848.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3166" depart="2849.40" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3167" depart="2850.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3168" depart="2851.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3169" depart="2852.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3170" depart="2853.00" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3171" depart="2853.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3172" depart="2854.80" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3173" depart="2855.70" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3174" depart="2856.60" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3175" depart="2857.50" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3176" depart="2858.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3177" depart="2859.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3178" depart="2860.20" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3179" depart="2861.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3180" depart="2862.00" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3181" depart="2862.90" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3182" depart="2863.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3183" depart="2864.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3184" depart="2865.60" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3185" depart="2866.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3186" depart="2867.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3187" depart="2868.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3188" depart="2869.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3189" depart="2870.10" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3190" depart="2871.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3191" depart="2871.90" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3192" depart="2872.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3193" depart="2873.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3194" depart="2874.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3195" depart="2875.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3196" depart="2876.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3197" depart="2877.30" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3198" depart="2878.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3199" depart="2879.10" departLane="best" departSpeed="max">
        <route edges="D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3200" depart="2880.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3201" depart="2880.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3202" depart="2881.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3203" depart="2882.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3204" depart="2883.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3205" depart="2884.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3206" depart="2885.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3207" depart="2886.30" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3208" depart="2887.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3209" depart="2888.10" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3210" depart="2889.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3211" depart="2889.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3212" depart="2890.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3213" depart="2891.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3214" depart="2892.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3215" depart="2893.50" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3216" depart="2894.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3217" depart="2895.30" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3218" depart="2896.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3219" depart="2897.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3220" depart="2898.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3221" depart="2898.90" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3222" depart="2899.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3223" depart="2900.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3224" depart="2901.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3225" depart="2902.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3226" depart="2903.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3227" depart="2904.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3228" depart="2905.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3229" depart="2906.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3230" depart="2907.00" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3231" depart="2907.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3232" depart="2908.80" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3233" depart="2909.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3234" depart="2910.60" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3235" depart="2911.50" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3236" depart="2912.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3237" depart="2913.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3238" depart="2914.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3239" depart="2915.10" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3240" depart="2916.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3241" depart="2916.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3242" depart="2917.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3243" depart="2918.70" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3244" depart="2919.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3245" depart="2920.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3246" depart="2921.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3247" depart="2922.30" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3248" depart="2923.20" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3249" depart="2924.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3250" depart="2925.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3251" depart="2925.90" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3252" depart="2926.80" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3253" depart="2927.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3254" depart="2928.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3255" depart="2929.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3256" depart="2930.40" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3257" depart="2931.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3258" depart="2932.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3259" depart="2933.10" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3260" depart="2934.00" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3261" depart="2934.90" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3262" depart="2935.80" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3263" depart="2936.70" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3264" depart="2937.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3265" depart="2938.50" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3266" depart="2939.40" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3267" depart="2940.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3268" depart="2941.20" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3269" depart="2942.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3270" depart="2943.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3271" depart="2943.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3272" depart="2944.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3273" depart="2945.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3274" depart="2946.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3275" depart="2947.50" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3276" depart="2948.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3277" depart="2949.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3278" depart="2950.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3279" depart="2951.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3280" depart="2952.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3281" depart="2952.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3282" depart="2953.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3283" depart="2954.70" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3284" depart="2955.60" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3285" depart="2956.50" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3286" depart="2957.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3287" depart="2958.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3288" depart="2959.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3289" depart="2960.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3290" depart="2961.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3291" depart="2961.90" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3292" depart="2962.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3293" depart="2963.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3294" depart="2964.60" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3295" depart="2965.50" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3296" depart="2966.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3297" depart="2967.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3298" depart="2968.20" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3299" depart="2969.10" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3300" depart="2970.00" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3301" depart="2970.90" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3302" depart="2971.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3303" depart="2972.70" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3304" depart="2973.60" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3305" depart="2974.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3306" depart="2975.40" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3307" depart="2976.30" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3308" depart="2977.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3309" depart="2978.10" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3310" depart="2979.00" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3311" depart="2979.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3312" depart="2980.80" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3313" depart="2981.70" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3314" depart="2982.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3315" depart="2983.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3316" depart="2984.40" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3317" depart="2985.30" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3318" depart="2986.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3319" depart="2987.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3320" depart="2988.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3321" depart="2988.90" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3322" depart="2989.80" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3323" depart="2990.70" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3324" depart="2991.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3325" depart="2992.50" departLane="best" departSpeed="max">
        <route edges="C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3326" depart="2993.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3327" depart="2994.30" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3328" depart="2995.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3329" depart="2996.10" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3330" depart="2997.00" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3331" depart="2997.90" departLane="best" departSpeed="max">
        <route edges="E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3332" depart="2998.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3333" depart="2999.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3334" depart="3000.60" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3335" depart="3001.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3336" depart="3002.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3337" depart="3003.30" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3338" depart="3004.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3339" depart="3005.10" departLane="best" departSpeed="max">
        <route edges="D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3340" depart="3006.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3341" depart="3006.90" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3342" depart="3007.80" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3343" depart="3008.70" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3344" depart="3009.60" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3345" depart="3010.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3346" depart="3011.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3347" depart="3012.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3348" depart="3013.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3349" depart="3014.10" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3350" depart="3015.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3351" depart="3015.90" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3352" depart="3016.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3353" depart="3017.70" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3354" depart="3018.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3355" depart="3019.50" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3356" depart="3020.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3357" depart="3021.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3358" depart="3022.20" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3359" depart="3023.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3360" depart="3024.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3361" depart="3024.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3362" depart="3025.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3363" depart="3026.70" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3364" depart="3027.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3365" depart="3028.50" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3366" depart="3029.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3367" depart="3030.30" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3368" depart="3031.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3369" depart="3032.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3370" depart="3033.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3371" depart="3033.90" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3372" depart="3034.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3373" depart="3035.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3374" depart="3036.60" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3375" depart="3037.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3376" depart="3038.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3377" depart="3039.30" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3378" depart="3040.20" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3379" depart="3041.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3380" depart="3042.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3381" depart="3042.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3382" depart="3043.80" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3383" depart="3044.70" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3384" depart="3045.60" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3385" depart="3046.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3386" depart="3047.40" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3387" depart="3048.30" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3388" depart="3049.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3389" depart="3050.10" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3390" depart="3051.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3391" depart="3051.90" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3392" depart="3052.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3393" depart="3053.70" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3394" depart="3054.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3395" depart="3055.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3396" depart="3056.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3397" depart="3057.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3398" depart="3058.20" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3399" depart="3059.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3400" depart="3060.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3401" depart="3060.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3402" depart="3061.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3403" depart="3062.70" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3404" depart="3063.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3405" depart="3064.50" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3406" depart="3065.40" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3407" depart="3066.30" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3408" depart="3067.20" departLane="best" departSpeed="max">
        <route edges="A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3409" depart="3068.10" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3410" depart="3069.00" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3411" depart="3069.90" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3412" depart="3070.80" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3413" depart="3071.70" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3414" depart="3072.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3415" depart="3073.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3416" depart="3074.40" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3417" depart="3075.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3418" depart="3076.20" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3419" depart="3077.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3420" depart="3078.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3421" depart="3078.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3422" depart="3079.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3423" depart="3080.70" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3424" depart="3081.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3425" depart="3082.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3426" depart="3083.40" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3427" depart="3084.30" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3428" depart="3085.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3429" depart="3086.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3430" depart="3087.00" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3431" depart="3087.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3432" depart="3088.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3433" depart="3089.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3434" depart="3090.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3435" depart="3091.50" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3436" depart="3092.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3437" depart="3093.30" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3438" depart="3094.20" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3439" depart="3095.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3440" depart="3096.00" departLane="best" departSpeed="max">
        <route edges="top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3441" depart="3096.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3442" depart="3097.80" departLane="best" departSpeed="max">
        <route edges="B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3443" depart="3098.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3444" depart="3099.60" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3445" depart="3100.50" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3446" depart="3101.40" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3447" depart="3102.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3448" depart="3103.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3449" depart="3104.10" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3450" depart="3105.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3451" depart="3105.90" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3452" depart="3106.80" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3453" depart="3107.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3454" depart="3108.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3455" depart="3109.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3456" depart="3110.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3457" depart="3111.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3458" depart="3112.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3459" depart="3113.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3460" depart="3114.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3461" depart="3114.90" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3462" depart="3115.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3463" depart="3116.70" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3464" depart="3117.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3465" depart="3118.50" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3466" depart="3119.40" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3467" depart="3120.30" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3468" depart="3121.20" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3469" depart="3122.10" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3470" depart="3123.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3471" depart="3123.90" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3472" depart="3124.80" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3473" depart="3125.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3474" depart="3126.60" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3475" depart="3127.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3476" depart="3128.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3477" depart="3129.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3478" depart="3130.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3479" depart="3131.10" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3480" depart="3132.00" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3481" depart="3132.90" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3482" depart="3133.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3483" depart="3134.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3484" depart="3135.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3485" depart="3136.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3486" depart="3137.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3487" depart="3138.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3488" depart="3139.20" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3489" depart="3140.10" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3490" depart="3141.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3491" depart="3141.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3492" depart="3142.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3493" depart="3143.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3494" depart="3144.60" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3495" depart="3145.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3496" depart="3146.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3497" depart="3147.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3498" depart="3148.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3499" depart="3149.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3500" depart="3150.00" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3501" depart="3150.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3502" depart="3151.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3503" depart="3152.70" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3504" depart="3153.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3505" depart="3154.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3506" depart="3155.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3507" depart="3156.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3508" depart="3157.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3509" depart="3158.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3510" depart="3159.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3511" depart="3159.90" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3512" depart="3160.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3513" depart="3161.70" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3514" depart="3162.60" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3515" depart="3163.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3516" depart="3164.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3517" depart="3165.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3518" depart="3166.20" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3519" depart="3167.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3520" depart="3168.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3521" depart="3168.90" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3522" depart="3169.80" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3523" depart="3170.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3524" depart="3171.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3525" depart="3172.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3526" depart="3173.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3527" depart="3174.30" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3528" depart="3175.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3529" depart="3176.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3530" depart="3177.00" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3531" depart="3177.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3532" depart="3178.80" departLane="best" departSpeed="max">
        <route edges="C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3533" depart="3179.70" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3534" depart="3180.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3535" depart="3181.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3536" depart="3182.40" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3537" depart="3183.30" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3538" depart="3184.20" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3539" depart="3185.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3540" depart="3186.00" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3541" depart="3186.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3542" depart="3187.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3543" depart="3188.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3544" depart="3189.60" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3545" depart="3190.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3546" depart="3191.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3547" depart="3192.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3548" depart="3193.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3549" depart="3194.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3550" depart="3195.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3551" depart="3195.90" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3552" depart="3196.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3553" depart="3197.70" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3554" depart="3198.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3555" depart="3199.50" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3556" depart="3200.40" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3557" depart="3201.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3558" depart="3202.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3559" depart="3203.10" departLane="best" departSpeed="max">
        <route edges="left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3560" depart="3204.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3561" depart="3204.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3562" depart="3205.80" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3563" depart="3206.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3564" depart="3207.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3565" depart="3208.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3566" depart="3209.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3567" depart="3210.30" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3568" depart="3211.20" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3569" depart="3212.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3570" depart="3213.00" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3571" depart="3213.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3572" depart="3214.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3573" depart="3215.70" departLane="best" departSpeed="max">
        <route edges="D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3574" depart="3216.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3575" depart="3217.50" departLane="best" departSpeed="max">
        <route edges="B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3576" depart="3218.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3577" depart="3219.30" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3578" depart="3220.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3579" depart="3221.10" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3580" depart="3222.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3581" depart="3222.90" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3582" depart="3223.80" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3583" depart="3224.70" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3584" depart="3225.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3585" depart="3226.50" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3586" depart="3227.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3587" depart="3228.30" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3588" depart="3229.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3589" depart="3230.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3590" depart="3231.00" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3591" depart="3231.90" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3592" depart="3232.80" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3593" depart="3233.70" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3594" depart="3234.60" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3595" depart="3235.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3596" depart="3236.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3597" depart="3237.30" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3598" depart="3238.20" departLane="best" departSpeed="max">
        <route edges="E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3599" depart="3239.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3600" depart="3240.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3601" depart="3240.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3602" depart="3241.80" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3603" depart="3242.70" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3604" depart="3243.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3605" depart="3244.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3606" depart="3245.40" departLane="best" departSpeed="max">
        <route edges="A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3607" depart="3246.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3608" depart="3247.20" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3609" depart="3248.10" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3610" depart="3249.00" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3611" depart="3249.90" departLane="best" departSpeed="max">
        <route edges="B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3612" depart="3250.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3613" depart="3251.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3614" depart="3252.60" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3615" depart="3253.50" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3616" depart="3254.40" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3617" depart="3255.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3618" depart="3256.20" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3619" depart="3257.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3620" depart="3258.00" departLane="best" departSpeed="max">
        <route edges="D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3621" depart="3258.90" departLane="best" departSpeed="max">
        <route edges="E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3622" depart="3259.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3623" depart="3260.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3624" depart="3261.60" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3625" depart="3262.50" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3626" depart="3263.40" departLane="best" departSpeed="max">
        <route edges="C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3627" depart="3264.30" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3628" depart="3265.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3629" depart="3266.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3630" depart="3267.00" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3631" depart="3267.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3632" depart="3268.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3633" depart="3269.70" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3634" depart="3270.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3635" depart="3271.50" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3636" depart="3272.40" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3637" depart="3273.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3638" depart="3274.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3639" depart="3275.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3640" depart="3276.00" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3641" depart="3276.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3642" depart="3277.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3643" depart="3278.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3644" depart="3279.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3645" depart="3280.50" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3646" depart="3281.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3647" depart="3282.30" departLane="best" departSpeed="max">
        <route edges="A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3648" depart="3283.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3649" depart="3284.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3650" depart="3285.00" departLane="best" departSpeed="max">
        <route edges="top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3651" depart="3285.90" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3652" depart="3286.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3653" depart="3287.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3654" depart="3288.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3655" depart="3289.50" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3656" depart="3290.40" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3657" depart="3291.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3658" depart="3292.20" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3659" depart="3293.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3660" depart="3294.00" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3661" depart="3294.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3662" depart="3295.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2D2 E2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3663" depart="3296.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3664" depart="3297.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3665" depart="3298.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3666" depart="3299.40" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3667" depart="3300.30" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3668" depart="3301.20" departLane="best" departSpeed="max">
        <route edges="C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3669" depart="3302.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3670" depart="3303.00" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3671" depart="3303.90" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3672" depart="3304.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3673" depart="3305.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3674" depart="3306.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3675" depart="3307.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3676" depart="3308.40" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3677" depart="3309.30" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3678" depart="3310.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3679" depart="3311.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3680" depart="3312.00" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3681" depart="3312.90" departLane="best" departSpeed="max">
        <route edges="B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3682" depart="3313.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3683" depart="3314.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3684" depart="3315.60" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3685" depart="3316.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3686" depart="3317.40" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3687" depart="3318.30" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3688" depart="3319.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3689" depart="3320.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3690" depart="3321.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3691" depart="3321.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3692" depart="3322.80" departLane="best" departSpeed="max">
        <route edges="E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3693" depart="3323.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3694" depart="3324.60" departLane="best" departSpeed="max">
        <route edges="B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2B1 B2B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3695" depart="3325.50" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3696" depart="3326.40" departLane="best" departSpeed="max">
        <route edges="D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3697" depart="3327.30" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3698" depart="3328.20" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3699" depart="3329.10" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3700" depart="3330.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3701" depart="3330.90" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3702" depart="3331.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3703" depart="3332.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3704" depart="3333.60" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3705" depart="3334.50" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3706" depart="3335.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3707" depart="3336.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3708" depart="3337.20" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3709" depart="3338.10" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3710" depart="3339.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3711" depart="3339.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3712" depart="3340.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3713" depart="3341.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3714" depart="3342.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3715" depart="3343.50" departLane="best" departSpeed="max">
        <route edges="C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3716" depart="3344.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3717" depart="3345.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3718" depart="3346.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3719" depart="3347.10" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3720" depart="3348.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2C1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3721" depart="3348.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3722" depart="3349.80" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3723" depart="3350.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3724" depart="3351.60" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3725" depart="3352.50" departLane="best" departSpeed="max">
        <route edges="E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3726" depart="3353.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3727" depart="3354.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3728" depart="3355.20" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3729" depart="3356.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3730" depart="3357.00" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3731" depart="3357.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3732" depart="3358.80" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3733" depart="3359.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3734" depart="3360.60" departLane="best" departSpeed="max">
        <route edges="D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3735" depart="3361.50" departLane="best" departSpeed="max">
        <route edges="C0C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3736" depart="3362.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3737" depart="3363.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3738" depart="3364.20" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3739" depart="3365.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3740" depart="3366.00" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3741" depart="3366.90" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3742" depart="3367.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3743" depart="3368.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3744" depart="3369.60" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3745" depart="3370.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3746" depart="3371.40" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3747" depart="3372.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3748" depart="3373.20" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3749" depart="3374.10" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3750" depart="3375.00" departLane="best" departSpeed="max">
        <route edges="B1B0 B1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3751" depart="3375.90" departLane="best" departSpeed="max">
        <route edges="bottom2C0.120.00 C0C1 C0C1.120.00 C1B1 C1B1.120.00 B1A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3752" depart="3376.80" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3753" depart="3377.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3754" depart="3378.60" departLane="best" departSpeed="max">
        <route edges="B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3755" depart="3379.50" departLane="best" departSpeed="max">
        <route edges="E0D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3756" depart="3380.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3757" depart="3381.30" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3758" depart="3382.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3759" depart="3383.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3760" depart="3384.00" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3761" depart="3384.90" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3762" depart="3385.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3763" depart="3386.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3764" depart="3387.60" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3765" depart="3388.50" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3766" depart="3389.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3767" depart="3390.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3768" depart="3391.20" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3769" depart="3392.10" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3770" depart="3393.00" departLane="best" departSpeed="max">
        <route edges="E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3771" depart="3393.90" departLane="best" departSpeed="max">
        <route edges="A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3772" depart="3394.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3773" depart="3395.70" departLane="best" departSpeed="max">
        <route edges="B2B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3774" depart="3396.60" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3775" depart="3397.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3776" depart="3398.40" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3777" depart="3399.30" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3778" depart="3400.20" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3779" depart="3401.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3780" depart="3402.00" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3781" depart="3402.90" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3782" depart="3403.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3783" depart="3404.70" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3784" depart="3405.60" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3785" depart="3406.50" departLane="best" departSpeed="max">
        <route edges="E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3786" depart="3407.40" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D0 D1D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3787" depart="3408.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3788" depart="3409.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3789" depart="3410.10" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3790" depart="3411.00" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3791" depart="3411.90" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3792" depart="3412.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3793" depart="3413.70" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3794" depart="3414.60" departLane="best" departSpeed="max">
        <route edges="C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3795" depart="3415.50" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3796" depart="3416.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3797" depart="3417.30" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3798" depart="3418.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3799" depart="3419.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3800" depart="3420.00" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3801" depart="3420.90" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3802" depart="3421.80" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3803" depart="3422.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3804" depart="3423.60" departLane="best" departSpeed="max">
        <route edges="A0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3805" depart="3424.50" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3806" depart="3425.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3807" depart="3426.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3808" depart="3427.20" departLane="best" departSpeed="max">
        <route edges="B1A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3809" depart="3428.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3810" depart="3429.00" departLane="best" departSpeed="max">
        <route edges="top4E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3811" depart="3429.90" departLane="best" departSpeed="max">
        <route edges="D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3812" depart="3430.80" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3813" depart="3431.70" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3814" depart="3432.60" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3815" depart="3433.50" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3816" depart="3434.40" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3817" depart="3435.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3818" depart="3436.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3819" depart="3437.10" departLane="best" departSpeed="max">
        <route edges="E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3820" depart="3438.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3821" depart="3438.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3822" depart="3439.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3823" depart="3440.70" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3824" depart="3441.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3825" depart="3442.50" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3826" depart="3443.40" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3827" depart="3444.30" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3828" depart="3445.20" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1B0 B1B0.120.00 B0C0 B0C0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3829" depart="3446.10" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3830" depart="3447.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3831" depart="3447.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3832" depart="3448.80" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3833" depart="3449.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3834" depart="3450.60" departLane="best" departSpeed="max">
        <route edges="D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3835" depart="3451.50" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3836" depart="3452.40" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0D0 C0D0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3837" depart="3453.30" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3838" depart="3454.20" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3839" depart="3455.10" departLane="best" departSpeed="max">
        <route edges="D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3840" depart="3456.00" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3841" depart="3456.90" departLane="best" departSpeed="max">
        <route edges="D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3842" depart="3457.80" departLane="best" departSpeed="max">
        <route edges="A2A1 A2A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3843" depart="3458.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3844" depart="3459.60" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3845" depart="3460.50" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3846" depart="3461.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3847" depart="3462.30" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3848" depart="3463.20" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3849" depart="3464.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3850" depart="3465.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3851" depart="3465.90" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3852" depart="3466.80" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3853" depart="3467.70" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3854" depart="3468.60" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3855" depart="3469.50" departLane="best" departSpeed="max">
        <route edges="E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3856" depart="3470.40" departLane="best" departSpeed="max">
        <route edges="A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3857" depart="3471.30" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3858" depart="3472.20" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3859" depart="3473.10" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1A2 A1A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3860" depart="3474.00" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3861" depart="3474.90" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3862" depart="3475.80" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3863" depart="3476.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3864" depart="3477.60" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3865" depart="3478.50" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3866" depart="3479.40" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3867" depart="3480.30" departLane="best" departSpeed="max">
        <route edges="D0E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3868" depart="3481.20" departLane="best" departSpeed="max">
        <route edges="E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3869" depart="3482.10" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3870" depart="3483.00" departLane="best" departSpeed="max">
        <route edges="A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3871" depart="3483.90" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3872" depart="3484.80" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3873" depart="3485.70" departLane="best" departSpeed="max">
        <route edges="bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3874" depart="3486.60" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3875" depart="3487.50" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3876" depart="3488.40" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2top3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3877" depart="3489.30" departLane="best" departSpeed="max">
        <route edges="top4E2 top4E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3878" depart="3490.20" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3879" depart="3491.10" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3880" depart="3492.00" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3881" depart="3492.90" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3882" depart="3493.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3883" depart="3494.70" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3884" depart="3495.60" departLane="best" departSpeed="max">
        <route edges="C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3885" depart="3496.50" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3886" depart="3497.40" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3887" depart="3498.30" departLane="best" departSpeed="max">
        <route edges="D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3888" depart="3499.20" departLane="best" departSpeed="max">
        <route edges="B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3889" depart="3500.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3890" depart="3501.00" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3891" depart="3501.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3892" depart="3502.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3893" depart="3503.70" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3894" depart="3504.60" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3895" depart="3505.50" departLane="best" departSpeed="max">
        <route edges="C1D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3896" depart="3506.40" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3897" depart="3507.30" departLane="best" departSpeed="max">
        <route edges="A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0D1 D0D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3898" depart="3508.20" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3899" depart="3509.10" departLane="best" departSpeed="max">
        <route edges="C2B2.120.00 B2B1 B2B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3900" depart="3510.00" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3901" depart="3510.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3902" depart="3511.80" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3903" depart="3512.70" departLane="best" departSpeed="max">
        <route edges="bottom1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3904" depart="3513.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3905" depart="3514.50" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3906" depart="3515.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3907" depart="3516.30" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1E0 E1E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3908" depart="3517.20" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3909" depart="3518.10" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3910" depart="3519.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3911" depart="3519.90" departLane="best" departSpeed="max">
        <route edges="A1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3912" depart="3520.80" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2left2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3913" depart="3521.70" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3914" depart="3522.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3915" depart="3523.50" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3916" depart="3524.40" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3917" depart="3525.30" departLane="best" departSpeed="max">
        <route edges="D0C0.120.00 C0B0 C0B0.120.00 B0bottom1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3918" depart="3526.20" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3919" depart="3527.10" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3920" depart="3528.00" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3921" depart="3528.90" departLane="best" departSpeed="max">
        <route edges="B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3922" depart="3529.80" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3923" depart="3530.70" departLane="best" departSpeed="max">
        <route edges="B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3924" depart="3531.60" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3925" depart="3532.50" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3926" depart="3533.40" departLane="best" departSpeed="max">
        <route edges="A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3927" depart="3534.30" departLane="best" departSpeed="max">
        <route edges="right2E2.120.00 E2D2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3928" depart="3535.20" departLane="best" departSpeed="max">
        <route edges="E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3929" depart="3536.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2B1 B2B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3930" depart="3537.00" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3931" depart="3537.90" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2C2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3932" depart="3538.80" departLane="best" departSpeed="max">
        <route edges="D0D1 D0D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3933" depart="3539.70" departLane="best" departSpeed="max">
        <route edges="D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2top0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3934" depart="3540.60" departLane="best" departSpeed="max">
        <route edges="E1E2 E1E2.120.00 E2D2 E2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3935" depart="3541.50" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1B0 B1B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3936" depart="3542.40" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3937" depart="3543.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3938" depart="3544.20" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2D2 E2D2.120.00 D2C2 D2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3939" depart="3545.10" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3940" depart="3546.00" departLane="best" departSpeed="max">
        <route edges="B1B2.120.00 B2A2 B2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3941" depart="3546.90" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3942" depart="3547.80" departLane="best" departSpeed="max">
        <route edges="C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3943" depart="3548.70" departLane="best" departSpeed="max">
        <route edges="C2D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3944" depart="3549.60" departLane="best" departSpeed="max">
        <route edges="C1C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3945" depart="3550.50" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3946" depart="3551.40" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3947" depart="3552.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3948" depart="3553.20" departLane="best" departSpeed="max">
        <route edges="D1D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3949" depart="3554.10" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3950" depart="3555.00" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3951" depart="3555.90" departLane="best" departSpeed="max">
        <route edges="top0A2 top0A2.120.00 A2B2 A2B2.120.00 B2top1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3952" depart="3556.80" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0D1 D0D1.120.00 D1D2 D1D2.120.00 D2C2 D2C2.120.00 C2B2 C2B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3953" depart="3557.70" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B0 B1B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3954" depart="3558.60" departLane="best" departSpeed="max">
        <route edges="D2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3955" depart="3559.50" departLane="best" departSpeed="max">
        <route edges="C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3956" depart="3560.40" departLane="best" departSpeed="max">
        <route edges="right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1B2 B1B2.120.00 B2A2 B2A2.120.00 A2A1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3957" depart="3561.30" departLane="best" departSpeed="max">
        <route edges="bottom1B0 bottom1B0.120.00 B0C0 B0C0.120.00 C0bottom2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3958" depart="3562.20" departLane="best" departSpeed="max">
        <route edges="B0A0 B0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3959" depart="3563.10" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3960" depart="3564.00" departLane="best" departSpeed="max">
        <route edges="A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3961" depart="3564.90" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3962" depart="3565.80" departLane="best" departSpeed="max">
        <route edges="left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3963" depart="3566.70" departLane="best" departSpeed="max">
        <route edges="A0B0 A0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3964" depart="3567.60" departLane="best" departSpeed="max">
        <route edges="left0A0 left0A0.120.00 A0B0 A0B0.120.00 B0C0 B0C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0E1 E0E1.120.00 E1E2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3965" depart="3568.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3966" depart="3569.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2C1 C2C1.120.00 C1D1 C1D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3967" depart="3570.30" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3968" depart="3571.20" departLane="best" departSpeed="max">
        <route edges="bottom3D0 bottom3D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3969" depart="3572.10" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3970" depart="3573.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0 C0D0.120.00 D0E0 D0E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3971" depart="3573.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3972" depart="3574.80" departLane="best" departSpeed="max">
        <route edges="C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1A1 B1A1.120.00 A1A0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3973" depart="3575.70" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1A1 B1A1.120.00 A1left1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3974" depart="3576.60" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0B0 A0B0.120.00 B0B1 B0B1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3975" depart="3577.50" departLane="best" departSpeed="max">
        <route edges="top2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3976" depart="3578.40" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3977" depart="3579.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0C0 D0C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3978" depart="3580.20" departLane="best" departSpeed="max">
        <route edges="bottom4E0 bottom4E0.120.00 E0E1 E0E1.120.00 E1D1 E1D1.120.00 D1C1 D1C1.120.00 C1C0 C1C0.120.00 C0D0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3979" depart="3581.10" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3980" depart="3582.00" departLane="best" departSpeed="max">
        <route edges="D1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3981" depart="3582.90" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3982" depart="3583.80" departLane="best" departSpeed="max">
        <route edges="bottom4E0.120.00 E0E1 E0E1.120.00 E1E2 E1E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3983" depart="3584.70" departLane="best" departSpeed="max">
        <route edges="right1E1.120.00 E1E0 E1E0.120.00 E0right0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3984" depart="3585.60" departLane="best" departSpeed="max">
        <route edges="right0E0 right0E0.120.00 E0D0 E0D0.120.00 D0C0 D0C0.120.00 C0C1 C0C1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3985" depart="3586.50" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2D1 D2D1.120.00 D1C1 D1C1.120.00 C1B1 C1B1.120.00 B1B2 B1B2.120.00 B2C2 B2C2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3986" depart="3587.40" departLane="best" departSpeed="max">
        <route edges="bottom0A0 bottom0A0.120.00 A0A1 A0A1.120.00 A1A2 A1A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3987" depart="3588.30" departLane="best" departSpeed="max">
        <route edges="top3D2 top3D2.120.00 D2E2 D2E2.120.00 E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3988" depart="3589.20" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2C1 C2C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00 B0A0 B0A0.120.00 A0left0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3989" depart="3590.10" departLane="best" departSpeed="max">
        <route edges="left2A2 left2A2.120.00 A2B2 A2B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3990" depart="3591.00" departLane="best" departSpeed="max">
        <route edges="E2E1 E2E1.120.00 E1E0 E1E0.120.00 E0bottom4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3991" depart="3591.90" departLane="best" departSpeed="max">
        <route edges="right2E2 right2E2.120.00 E2E1 E2E1.120.00 E1D1 E1D1.120.00 D1D2 D1D2.120.00 D2E2 D2E2.120.00 E2right2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3992" depart="3592.80" departLane="best" departSpeed="max">
        <route edges="B1C1.120.00 C1C2 C1C2.120.00 C2D2 C2D2.120.00 D2D1"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3993" depart="3593.70" departLane="best" departSpeed="max">
        <route edges="top2C2 top2C2.120.00 C2D2 C2D2.120.00 D2D1 D2D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3994" depart="3594.60" departLane="best" departSpeed="max">
        <route edges="right1E1 right1E1.120.00 E1D1 E1D1.120.00 D1D0 D1D0.120.00 D0bottom3"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3995" depart="3595.50" departLane="best" departSpeed="max">
        <route edges="C0B0 C0B0.120.00 B0B1 B0B1.120.00 B1C1 B1C1.120.00 C1C2 C1C2.120.00 C2top2"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3996" depart="3596.40" departLane="best" departSpeed="max">
        <route edges="top1B2 top1B2.120.00 B2C2 B2C2.120.00 C2D2 C2D2.120.00 D2E2 D2E2.120.00 E2top4"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3997" depart="3597.30" departLane="best" departSpeed="max">
        <route edges="left1A1 left1A1.120.00 A1B1 A1B1.120.00 B1C1 B1C1.120.00 C1C0 C1C0.120.00 C0B0 C0B0.120.00"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3998" depart="3598.20" departLane="best" departSpeed="max">
        <route edges="top0A2.120.00 A2A1 A2A1.120.00 A1A0 A1A0.120.00 A0bottom0"/>
    </vehicle>
    <vehicle id="grid3x5-heavy_3999" depart="3599.10" departLane="best" departSpeed="max">
        <route edges="bottom2C0 bottom2C0.120.00 C0C1 C0C1.120.00 C1D1 C1D1.120.00 D1E1 D1E1.120.00 E1right1"/>
    </vehicle>
</routes>
