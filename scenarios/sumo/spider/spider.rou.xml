<?xml version="1.0" encoding="UTF-8"?>



<routes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd">
    <vehicle id="spider_0" depart="0.00" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_1" depart="1.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_2" depart="3.60" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_3" depart="5.40" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_4" depart="7.20" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_5" depart="9.00" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B1 B5B1.116.34 B1B2"/>
    </vehicle>
    <vehicle id="spider_6" depart="10.80" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_7" depart="12.60" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4"/>
    </vehicle>
    <vehicle id="spider_8" depart="14.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_9" depart="16.20" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_10" depart="18.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_11" depart="19.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_12" depart="21.60" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_13" depart="23.40" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_14" depart="25.20" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_15" depart="27.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1"/>
    </vehicle>
    <vehicle id="spider_16" depart="28.80" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_17" depart="30.60" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_18" depart="32.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_19" depart="34.20" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_20" depart="36.00" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4"/>
    </vehicle>
    <vehicle id="spider_21" depart="37.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_22" depart="39.60" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_23" depart="41.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_24" depart="43.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B5"/>
    </vehicle>
    <vehicle id="spider_25" depart="45.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_26" depart="46.80" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_27" depart="48.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_28" depart="50.40" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_29" depart="52.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_30" depart="54.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5A1"/>
    </vehicle>
    <vehicle id="spider_31" depart="55.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_32" depart="57.60" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_33" depart="59.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_34" depart="61.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_35" depart="63.00" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_36" depart="64.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5"/>
    </vehicle>
    <vehicle id="spider_37" depart="66.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_38" depart="68.40" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_39" depart="70.20" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_40" depart="72.00" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4C4 B4C4.90.00 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_41" depart="73.80" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_42" depart="75.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_43" depart="77.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_44" depart="79.20" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_45" depart="81.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_46" depart="82.80" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_47" depart="84.60" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_48" depart="86.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_49" depart="88.20" departLane="best" departSpeed="max">
        <route edges="B2B3.116.34 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_50" depart="90.00" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_51" depart="91.80" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_52" depart="93.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_53" depart="95.40" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_54" depart="97.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_55" depart="99.00" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_56" depart="100.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_57" depart="102.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_58" depart="104.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_59" depart="106.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_60" depart="108.00" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_61" depart="109.80" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_62" depart="111.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_63" depart="113.40" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_64" depart="115.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_65" depart="117.00" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_66" depart="118.80" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_67" depart="120.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_68" depart="122.40" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_69" depart="124.20" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_70" depart="126.00" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_71" depart="127.80" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_72" depart="129.60" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_73" depart="131.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_74" depart="133.20" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_75" depart="135.00" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_76" depart="136.80" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_77" depart="138.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_78" depart="140.40" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_79" depart="142.20" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_80" depart="144.00" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_81" depart="145.80" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_82" depart="147.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_83" depart="149.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_84" depart="151.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_85" depart="153.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_86" depart="154.80" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_87" depart="156.60" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_88" depart="158.40" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_89" depart="160.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_90" depart="162.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_91" depart="163.80" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_92" depart="165.60" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_93" depart="167.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_94" depart="169.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_95" depart="171.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_96" depart="172.80" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_97" depart="174.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_98" depart="176.40" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_99" depart="178.20" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_100" depart="180.00" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_101" depart="181.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_102" depart="183.60" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_103" depart="185.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3"/>
    </vehicle>
    <vehicle id="spider_104" depart="187.20" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_105" depart="189.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_106" depart="190.80" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_107" depart="192.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_108" depart="194.40" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_109" depart="196.20" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_110" depart="198.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_111" depart="199.80" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_112" depart="201.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_113" depart="203.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_114" depart="205.20" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_115" depart="207.00" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_116" depart="208.80" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_117" depart="210.60" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_118" depart="212.40" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_119" depart="214.20" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_120" depart="216.00" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_121" depart="217.80" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_122" depart="219.60" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_123" depart="221.40" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_124" depart="223.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_125" depart="225.00" departLane="best" departSpeed="max">
        <route edges="B2B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_126" depart="226.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_127" depart="228.60" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_128" depart="230.40" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_129" depart="232.20" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_130" depart="234.00" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_131" depart="235.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2C1"/>
    </vehicle>
    <vehicle id="spider_132" depart="237.60" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_133" depart="239.40" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_134" depart="241.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_135" depart="243.00" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_136" depart="244.80" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_137" depart="246.60" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_138" depart="248.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_139" depart="250.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_140" depart="252.00" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_141" depart="253.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_142" depart="255.60" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_143" depart="257.40" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3C3"/>
    </vehicle>
    <vehicle id="spider_144" depart="259.20" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_145" depart="261.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_146" depart="262.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_147" depart="264.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_148" depart="266.40" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_149" depart="268.20" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_150" depart="270.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_151" depart="271.80" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_152" depart="273.60" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_153" depart="275.40" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_154" depart="277.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_155" depart="279.00" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_156" depart="280.80" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_157" depart="282.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_158" depart="284.40" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_159" depart="286.20" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_160" depart="288.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_161" depart="289.80" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_162" depart="291.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_163" depart="293.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_164" depart="295.20" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_165" depart="297.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_166" depart="298.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_167" depart="300.60" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_168" depart="302.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_169" depart="304.20" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_170" depart="306.00" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_171" depart="307.80" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_172" depart="309.60" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_173" depart="311.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_174" depart="313.20" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_175" depart="315.00" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_176" depart="316.80" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_177" depart="318.60" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_178" depart="320.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_179" depart="322.20" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2"/>
    </vehicle>
    <vehicle id="spider_180" depart="324.00" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_181" depart="325.80" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_182" depart="327.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_183" depart="329.40" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_184" depart="331.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_185" depart="333.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_186" depart="334.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_187" depart="336.60" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_188" depart="338.40" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_189" depart="340.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_190" depart="342.00" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_191" depart="343.80" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_192" depart="345.60" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_193" depart="347.40" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B3"/>
    </vehicle>
    <vehicle id="spider_194" depart="349.20" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_195" depart="351.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_196" depart="352.80" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_197" depart="354.60" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_198" depart="356.40" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_199" depart="358.20" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_200" depart="360.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_201" depart="361.80" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5"/>
    </vehicle>
    <vehicle id="spider_202" depart="363.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_203" depart="365.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_204" depart="367.20" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_205" depart="369.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_206" depart="370.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_207" depart="372.60" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_208" depart="374.40" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_209" depart="376.20" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_210" depart="378.00" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_211" depart="379.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_212" depart="381.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_213" depart="383.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_214" depart="385.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3C4"/>
    </vehicle>
    <vehicle id="spider_215" depart="387.00" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_216" depart="388.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3C2"/>
    </vehicle>
    <vehicle id="spider_217" depart="390.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_218" depart="392.40" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_219" depart="394.20" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_220" depart="396.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_221" depart="397.80" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_222" depart="399.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_223" depart="401.40" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_224" depart="403.20" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5"/>
    </vehicle>
    <vehicle id="spider_225" depart="405.00" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_226" depart="406.80" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_227" depart="408.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_228" depart="410.40" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_229" depart="412.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_230" depart="414.00" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_231" depart="415.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_232" depart="417.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_233" depart="419.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_234" depart="421.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_235" depart="423.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_236" depart="424.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_237" depart="426.60" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_238" depart="428.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_239" depart="430.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1"/>
    </vehicle>
    <vehicle id="spider_240" depart="432.00" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_241" depart="433.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_242" depart="435.60" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_243" depart="437.40" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4B3"/>
    </vehicle>
    <vehicle id="spider_244" depart="439.20" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_245" depart="441.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_246" depart="442.80" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_247" depart="444.60" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_248" depart="446.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_249" depart="448.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_250" depart="450.00" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_251" depart="451.80" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_252" depart="453.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_253" depart="455.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_254" depart="457.20" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_255" depart="459.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_256" depart="460.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2C1"/>
    </vehicle>
    <vehicle id="spider_257" depart="462.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_258" depart="464.40" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_259" depart="466.20" departLane="best" departSpeed="max">
        <route edges="C3C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_260" depart="468.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_261" depart="469.80" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4"/>
    </vehicle>
    <vehicle id="spider_262" depart="471.60" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_263" depart="473.40" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_264" depart="475.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_265" depart="477.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_266" depart="478.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_267" depart="480.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_268" depart="482.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_269" depart="484.20" departLane="best" departSpeed="max">
        <route edges="D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_270" depart="486.00" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_271" depart="487.80" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3A1 B3A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_272" depart="489.60" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_273" depart="491.40" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_274" depart="493.20" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_275" depart="495.00" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_276" depart="496.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_277" depart="498.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_278" depart="500.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_279" depart="502.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_280" depart="504.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_281" depart="505.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_282" depart="507.60" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_283" depart="509.40" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5A1 B5A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_284" depart="511.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_285" depart="513.00" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_286" depart="514.80" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_287" depart="516.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_288" depart="518.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_289" depart="520.20" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_290" depart="522.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_291" depart="523.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_292" depart="525.60" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_293" depart="527.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_294" depart="529.20" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_295" depart="531.00" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_296" depart="532.80" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1"/>
    </vehicle>
    <vehicle id="spider_297" depart="534.60" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_298" depart="536.40" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_299" depart="538.20" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_300" depart="540.00" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_301" depart="541.80" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_302" depart="543.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1"/>
    </vehicle>
    <vehicle id="spider_303" depart="545.40" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_304" depart="547.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_305" depart="549.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_306" depart="550.80" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_307" depart="552.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5"/>
    </vehicle>
    <vehicle id="spider_308" depart="554.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_309" depart="556.20" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_310" depart="558.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_311" depart="559.80" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_312" depart="561.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_313" depart="563.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_314" depart="565.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_315" depart="567.00" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_316" depart="568.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_317" depart="570.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_318" depart="572.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_319" depart="574.20" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_320" depart="576.00" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_321" depart="577.80" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_322" depart="579.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_323" depart="581.40" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_324" depart="583.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_325" depart="585.00" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_326" depart="586.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_327" depart="588.60" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4"/>
    </vehicle>
    <vehicle id="spider_328" depart="590.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_329" depart="592.20" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_330" depart="594.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_331" depart="595.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_332" depart="597.60" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_333" depart="599.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_334" depart="601.20" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_335" depart="603.00" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_336" depart="604.80" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_337" depart="606.60" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_338" depart="608.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_339" depart="610.20" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_340" depart="612.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_341" depart="613.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_342" depart="615.60" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_343" depart="617.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1"/>
    </vehicle>
    <vehicle id="spider_344" depart="619.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_345" depart="621.00" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_346" depart="622.80" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_347" depart="624.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_348" depart="626.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_349" depart="628.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_350" depart="630.00" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_351" depart="631.80" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_352" depart="633.60" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_353" depart="635.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_354" depart="637.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_355" depart="639.00" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_356" depart="640.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_357" depart="642.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_358" depart="644.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_359" depart="646.20" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_360" depart="648.00" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_361" depart="649.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1"/>
    </vehicle>
    <vehicle id="spider_362" depart="651.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_363" depart="653.40" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_364" depart="655.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_365" depart="657.00" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_366" depart="658.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_367" depart="660.60" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_368" depart="662.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_369" depart="664.20" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_370" depart="666.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_371" depart="667.80" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_372" depart="669.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_373" depart="671.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_374" depart="673.20" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_375" depart="675.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4C3 C4C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_376" depart="676.80" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_377" depart="678.60" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_378" depart="680.40" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_379" depart="682.20" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4C3 C4C3.292.67 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_380" depart="684.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_381" depart="685.80" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_382" depart="687.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_383" depart="689.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_384" depart="691.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_385" depart="693.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2"/>
    </vehicle>
    <vehicle id="spider_386" depart="694.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_387" depart="696.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_388" depart="698.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_389" depart="700.20" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5C5"/>
    </vehicle>
    <vehicle id="spider_390" depart="702.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34 B1A1"/>
    </vehicle>
    <vehicle id="spider_391" depart="703.80" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_392" depart="705.60" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_393" depart="707.40" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_394" depart="709.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_395" depart="711.00" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_396" depart="712.80" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_397" depart="714.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_398" depart="716.40" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_399" depart="718.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_400" depart="720.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_401" depart="721.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_402" depart="723.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_403" depart="725.40" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1"/>
    </vehicle>
    <vehicle id="spider_404" depart="727.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_405" depart="729.00" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_406" depart="730.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_407" depart="732.60" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1"/>
    </vehicle>
    <vehicle id="spider_408" depart="734.40" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3 A1B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_409" depart="736.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_410" depart="738.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_411" depart="739.80" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_412" depart="741.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_413" depart="743.40" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_414" depart="745.20" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_415" depart="747.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_416" depart="748.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1B1"/>
    </vehicle>
    <vehicle id="spider_417" depart="750.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_418" depart="752.40" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_419" depart="754.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_420" depart="756.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2C3 C2C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_421" depart="757.80" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_422" depart="759.60" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_423" depart="761.40" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_424" depart="763.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_425" depart="765.00" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_426" depart="766.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2"/>
    </vehicle>
    <vehicle id="spider_427" depart="768.60" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_428" depart="770.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_429" depart="772.20" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_430" depart="774.00" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_431" depart="775.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_432" depart="777.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_433" depart="779.40" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5"/>
    </vehicle>
    <vehicle id="spider_434" depart="781.20" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_435" depart="783.00" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_436" depart="784.80" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_437" depart="786.60" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_438" depart="788.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_439" depart="790.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_440" depart="792.00" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_441" depart="793.80" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_442" depart="795.60" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_443" depart="797.40" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_444" depart="799.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_445" depart="801.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_446" depart="802.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_447" depart="804.60" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B4 A1B4.90.00 B4B5"/>
    </vehicle>
    <vehicle id="spider_448" depart="806.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_449" depart="808.20" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_450" depart="810.00" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_451" depart="811.80" departLane="best" departSpeed="max">
        <route edges="C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_452" depart="813.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1C2"/>
    </vehicle>
    <vehicle id="spider_453" depart="815.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_454" depart="817.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_455" depart="819.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_456" depart="820.80" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_457" depart="822.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_458" depart="824.40" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_459" depart="826.20" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_460" depart="828.00" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_461" depart="829.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_462" depart="831.60" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_463" depart="833.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_464" depart="835.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_465" depart="837.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_466" depart="838.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_467" depart="840.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_468" depart="842.40" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_469" depart="844.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_470" depart="846.00" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_471" depart="847.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3 A1B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_472" depart="849.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_473" depart="851.40" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_474" depart="853.20" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_475" depart="855.00" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_476" depart="856.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_477" depart="858.60" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_478" depart="860.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_479" depart="862.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_480" depart="864.00" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_481" depart="865.80" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_482" depart="867.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_483" depart="869.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_484" depart="871.20" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_485" depart="873.00" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B3"/>
    </vehicle>
    <vehicle id="spider_486" depart="874.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_487" depart="876.60" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_488" depart="878.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_489" depart="880.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_490" depart="882.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_491" depart="883.80" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_492" depart="885.60" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_493" depart="887.40" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_494" depart="889.20" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_495" depart="891.00" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_496" depart="892.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_497" depart="894.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_498" depart="896.40" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_499" depart="898.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5"/>
    </vehicle>
    <vehicle id="spider_500" depart="900.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_501" depart="901.80" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_502" depart="903.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_503" depart="905.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_504" depart="907.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_505" depart="909.00" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_506" depart="910.80" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_507" depart="912.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_508" depart="914.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_509" depart="916.20" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_510" depart="918.00" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_511" depart="919.80" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2B1"/>
    </vehicle>
    <vehicle id="spider_512" depart="921.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_513" depart="923.40" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_514" depart="925.20" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4"/>
    </vehicle>
    <vehicle id="spider_515" depart="927.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_516" depart="928.80" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_517" depart="930.60" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5C5"/>
    </vehicle>
    <vehicle id="spider_518" depart="932.40" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_519" depart="934.20" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_520" depart="936.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_521" depart="937.80" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_522" depart="939.60" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_523" depart="941.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_524" depart="943.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_525" depart="945.00" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_526" depart="946.80" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_527" depart="948.60" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_528" depart="950.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_529" depart="952.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_530" depart="954.00" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_531" depart="955.80" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_532" depart="957.60" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_533" depart="959.40" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_534" depart="961.20" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_535" depart="963.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_536" depart="964.80" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_537" depart="966.60" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_538" depart="968.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B2 A1B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_539" depart="970.20" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4"/>
    </vehicle>
    <vehicle id="spider_540" depart="972.00" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_541" depart="973.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_542" depart="975.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_543" depart="977.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_544" depart="979.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_545" depart="981.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_546" depart="982.80" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_547" depart="984.60" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_548" depart="986.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_549" depart="988.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_550" depart="990.00" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_551" depart="991.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_552" depart="993.60" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_553" depart="995.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_554" depart="997.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_555" depart="999.00" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B3 A1B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_556" depart="1000.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_557" depart="1002.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_558" depart="1004.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1"/>
    </vehicle>
    <vehicle id="spider_559" depart="1006.20" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_560" depart="1008.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_561" depart="1009.80" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_562" depart="1011.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_563" depart="1013.40" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_564" depart="1015.20" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_565" depart="1017.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_566" depart="1018.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_567" depart="1020.60" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_568" depart="1022.40" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_569" depart="1024.20" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_570" depart="1026.00" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_571" depart="1027.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_572" depart="1029.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_573" depart="1031.40" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_574" depart="1033.20" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_575" depart="1035.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_576" depart="1036.80" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_577" depart="1038.60" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_578" depart="1040.40" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_579" depart="1042.20" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_580" depart="1044.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_581" depart="1045.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_582" depart="1047.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B5"/>
    </vehicle>
    <vehicle id="spider_583" depart="1049.40" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_584" depart="1051.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_585" depart="1053.00" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_586" depart="1054.80" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_587" depart="1056.60" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_588" depart="1058.40" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_589" depart="1060.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_590" depart="1062.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_591" depart="1063.80" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_592" depart="1065.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_593" depart="1067.40" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_594" depart="1069.20" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_595" depart="1071.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_596" depart="1072.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B2 A1B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_597" depart="1074.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_598" depart="1076.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_599" depart="1078.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_600" depart="1080.00" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_601" depart="1081.80" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_602" depart="1083.60" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_603" depart="1085.40" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_604" depart="1087.20" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_605" depart="1089.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_606" depart="1090.80" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_607" depart="1092.60" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_608" depart="1094.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_609" depart="1096.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5"/>
    </vehicle>
    <vehicle id="spider_610" depart="1098.00" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_611" depart="1099.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_612" depart="1101.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_613" depart="1103.40" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_614" depart="1105.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_615" depart="1107.00" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_616" depart="1108.80" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_617" depart="1110.60" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_618" depart="1112.40" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_619" depart="1114.20" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_620" depart="1116.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_621" depart="1117.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_622" depart="1119.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_623" depart="1121.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_624" depart="1123.20" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_625" depart="1125.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3"/>
    </vehicle>
    <vehicle id="spider_626" depart="1126.80" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4"/>
    </vehicle>
    <vehicle id="spider_627" depart="1128.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_628" depart="1130.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_629" depart="1132.20" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1"/>
    </vehicle>
    <vehicle id="spider_630" depart="1134.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_631" depart="1135.80" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_632" depart="1137.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4B4"/>
    </vehicle>
    <vehicle id="spider_633" depart="1139.40" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_634" depart="1141.20" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_635" depart="1143.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_636" depart="1144.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_637" depart="1146.60" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_638" depart="1148.40" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_639" depart="1150.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_640" depart="1152.00" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_641" depart="1153.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_642" depart="1155.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_643" depart="1157.40" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_644" depart="1159.20" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5C4 C5C4.292.67 C4C3"/>
    </vehicle>
    <vehicle id="spider_645" depart="1161.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_646" depart="1162.80" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_647" depart="1164.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4"/>
    </vehicle>
    <vehicle id="spider_648" depart="1166.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_649" depart="1168.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_650" depart="1170.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_651" depart="1171.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_652" depart="1173.60" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_653" depart="1175.40" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_654" depart="1177.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_655" depart="1179.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_656" depart="1180.80" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_657" depart="1182.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_658" depart="1184.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_659" depart="1186.20" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_660" depart="1188.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_661" depart="1189.80" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_662" depart="1191.60" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_663" depart="1193.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_664" depart="1195.20" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_665" depart="1197.00" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_666" depart="1198.80" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_667" depart="1200.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_668" depart="1202.40" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_669" depart="1204.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_670" depart="1206.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_671" depart="1207.80" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_672" depart="1209.60" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_673" depart="1211.40" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_674" depart="1213.20" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_675" depart="1215.00" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_676" depart="1216.80" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_677" depart="1218.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_678" depart="1220.40" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_679" depart="1222.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_680" depart="1224.00" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C5 C1C5.292.67 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_681" depart="1225.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_682" depart="1227.60" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_683" depart="1229.40" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_684" depart="1231.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_685" depart="1233.00" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_686" depart="1234.80" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1"/>
    </vehicle>
    <vehicle id="spider_687" depart="1236.60" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_688" depart="1238.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_689" depart="1240.20" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_690" depart="1242.00" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_691" depart="1243.80" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_692" depart="1245.60" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_693" depart="1247.40" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_694" depart="1249.20" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_695" depart="1251.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5"/>
    </vehicle>
    <vehicle id="spider_696" depart="1252.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_697" depart="1254.60" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_698" depart="1256.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_699" depart="1258.20" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_700" depart="1260.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_701" depart="1261.80" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_702" depart="1263.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_703" depart="1265.40" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_704" depart="1267.20" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_705" depart="1269.00" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_706" depart="1270.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_707" depart="1272.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_708" depart="1274.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_709" depart="1276.20" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_710" depart="1278.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_711" depart="1279.80" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_712" depart="1281.60" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_713" depart="1283.40" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1C5 C1C5.292.67 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_714" depart="1285.20" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_715" depart="1287.00" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_716" depart="1288.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_717" depart="1290.60" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_718" depart="1292.40" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_719" depart="1294.20" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5C1"/>
    </vehicle>
    <vehicle id="spider_720" depart="1296.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_721" depart="1297.80" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_722" depart="1299.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_723" depart="1301.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_724" depart="1303.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1A1"/>
    </vehicle>
    <vehicle id="spider_725" depart="1305.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_726" depart="1306.80" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_727" depart="1308.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_728" depart="1310.40" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_729" depart="1312.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_730" depart="1314.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_731" depart="1315.80" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_732" depart="1317.60" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_733" depart="1319.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_734" depart="1321.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_735" depart="1323.00" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_736" depart="1324.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_737" depart="1326.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5"/>
    </vehicle>
    <vehicle id="spider_738" depart="1328.40" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_739" depart="1330.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_740" depart="1332.00" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34 B5A1"/>
    </vehicle>
    <vehicle id="spider_741" depart="1333.80" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_742" depart="1335.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_743" depart="1337.40" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_744" depart="1339.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_745" depart="1341.00" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_746" depart="1342.80" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_747" depart="1344.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4C3 C4C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_748" depart="1346.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_749" depart="1348.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_750" depart="1350.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_751" depart="1351.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_752" depart="1353.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_753" depart="1355.40" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_754" depart="1357.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_755" depart="1359.00" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_756" depart="1360.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_757" depart="1362.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_758" depart="1364.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_759" depart="1366.20" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B4 B5B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_760" depart="1368.00" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_761" depart="1369.80" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_762" depart="1371.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_763" depart="1373.40" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_764" depart="1375.20" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34 B1C1"/>
    </vehicle>
    <vehicle id="spider_765" depart="1377.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_766" depart="1378.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_767" depart="1380.60" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_768" depart="1382.40" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_769" depart="1384.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_770" depart="1386.00" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_771" depart="1387.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_772" depart="1389.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_773" depart="1391.40" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_774" depart="1393.20" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_775" depart="1395.00" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_776" depart="1396.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3"/>
    </vehicle>
    <vehicle id="spider_777" depart="1398.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_778" depart="1400.40" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_779" depart="1402.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_780" depart="1404.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_781" depart="1405.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_782" depart="1407.60" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_783" depart="1409.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_784" depart="1411.20" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_785" depart="1413.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34 B1A1"/>
    </vehicle>
    <vehicle id="spider_786" depart="1414.80" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4"/>
    </vehicle>
    <vehicle id="spider_787" depart="1416.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_788" depart="1418.40" departLane="best" departSpeed="max">
        <route edges="C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_789" depart="1420.20" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_790" depart="1422.00" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_791" depart="1423.80" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_792" depart="1425.60" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_793" depart="1427.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_794" depart="1429.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_795" depart="1431.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_796" depart="1432.80" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_797" depart="1434.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_798" depart="1436.40" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_799" depart="1438.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_800" depart="1440.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_801" depart="1441.80" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_802" depart="1443.60" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_803" depart="1445.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_804" depart="1447.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5"/>
    </vehicle>
    <vehicle id="spider_805" depart="1449.00" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_806" depart="1450.80" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_807" depart="1452.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_808" depart="1454.40" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_809" depart="1456.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_810" depart="1458.00" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_811" depart="1459.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_812" depart="1461.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_813" depart="1463.40" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_814" depart="1465.20" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_815" depart="1467.00" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_816" depart="1468.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_817" depart="1470.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_818" depart="1472.40" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_819" depart="1474.20" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_820" depart="1476.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_821" depart="1477.80" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_822" depart="1479.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_823" depart="1481.40" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_824" depart="1483.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_825" depart="1485.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_826" depart="1486.80" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_827" depart="1488.60" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_828" depart="1490.40" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_829" depart="1492.20" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_830" depart="1494.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_831" depart="1495.80" departLane="best" departSpeed="max">
        <route edges="D5C5.90.00 C5C1 C5C1.292.67 C1B1"/>
    </vehicle>
    <vehicle id="spider_832" depart="1497.60" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_833" depart="1499.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_834" depart="1501.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4"/>
    </vehicle>
    <vehicle id="spider_835" depart="1503.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_836" depart="1504.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_837" depart="1506.60" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_838" depart="1508.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_839" depart="1510.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_840" depart="1512.00" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_841" depart="1513.80" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B2 A1B2.90.00 B2C2"/>
    </vehicle>
    <vehicle id="spider_842" depart="1515.60" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_843" depart="1517.40" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_844" depart="1519.20" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_845" depart="1521.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_846" depart="1522.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_847" depart="1524.60" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_848" depart="1526.40" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_849" depart="1528.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_850" depart="1530.00" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_851" depart="1531.80" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_852" depart="1533.60" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_853" depart="1535.40" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_854" depart="1537.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_855" depart="1539.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_856" depart="1540.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_857" depart="1542.60" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_858" depart="1544.40" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_859" depart="1546.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_860" depart="1548.00" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_861" depart="1549.80" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_862" depart="1551.60" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_863" depart="1553.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B3"/>
    </vehicle>
    <vehicle id="spider_864" depart="1555.20" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_865" depart="1557.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_866" depart="1558.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_867" depart="1560.60" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_868" depart="1562.40" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_869" depart="1564.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_870" depart="1566.00" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_871" depart="1567.80" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_872" depart="1569.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3C2"/>
    </vehicle>
    <vehicle id="spider_873" depart="1571.40" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_874" depart="1573.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_875" depart="1575.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_876" depart="1576.80" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_877" depart="1578.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_878" depart="1580.40" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_879" depart="1582.20" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_880" depart="1584.00" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_881" depart="1585.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_882" depart="1587.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_883" depart="1589.40" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_884" depart="1591.20" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_885" depart="1593.00" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_886" depart="1594.80" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B5"/>
    </vehicle>
    <vehicle id="spider_887" depart="1596.60" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B3 B2B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_888" depart="1598.40" departLane="best" departSpeed="max">
        <route edges="D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_889" depart="1600.20" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_890" depart="1602.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_891" depart="1603.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_892" depart="1605.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_893" depart="1607.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_894" depart="1609.20" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_895" depart="1611.00" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_896" depart="1612.80" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_897" depart="1614.60" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_898" depart="1616.40" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_899" depart="1618.20" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_900" depart="1620.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_901" depart="1621.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_902" depart="1623.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_903" depart="1625.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_904" depart="1627.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_905" depart="1629.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_906" depart="1630.80" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_907" depart="1632.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_908" depart="1634.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_909" depart="1636.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_910" depart="1638.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5C1"/>
    </vehicle>
    <vehicle id="spider_911" depart="1639.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_912" depart="1641.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_913" depart="1643.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_914" depart="1645.20" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_915" depart="1647.00" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2B3"/>
    </vehicle>
    <vehicle id="spider_916" depart="1648.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_917" depart="1650.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_918" depart="1652.40" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_919" depart="1654.20" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_920" depart="1656.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_921" depart="1657.80" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_922" depart="1659.60" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_923" depart="1661.40" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_924" depart="1663.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_925" depart="1665.00" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_926" depart="1666.80" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_927" depart="1668.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_928" depart="1670.40" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_929" depart="1672.20" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_930" depart="1674.00" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_931" depart="1675.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_932" depart="1677.60" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_933" depart="1679.40" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1C2 C1C2.292.67 C2C3"/>
    </vehicle>
    <vehicle id="spider_934" depart="1681.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_935" depart="1683.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_936" depart="1684.80" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1C1"/>
    </vehicle>
    <vehicle id="spider_937" depart="1686.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_938" depart="1688.40" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_939" depart="1690.20" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_940" depart="1692.00" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_941" depart="1693.80" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_942" depart="1695.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3"/>
    </vehicle>
    <vehicle id="spider_943" depart="1697.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_944" depart="1699.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_945" depart="1701.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_946" depart="1702.80" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_947" depart="1704.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_948" depart="1706.40" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_949" depart="1708.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_950" depart="1710.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_951" depart="1711.80" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_952" depart="1713.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_953" depart="1715.40" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C2 C3C2.292.67 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_954" depart="1717.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_955" depart="1719.00" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_956" depart="1720.80" departLane="best" departSpeed="max">
        <route edges="C2C1"/>
    </vehicle>
    <vehicle id="spider_957" depart="1722.60" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_958" depart="1724.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_959" depart="1726.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_960" depart="1728.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_961" depart="1729.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_962" depart="1731.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_963" depart="1733.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_964" depart="1735.20" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_965" depart="1737.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_966" depart="1738.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_967" depart="1740.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5"/>
    </vehicle>
    <vehicle id="spider_968" depart="1742.40" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C5 C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_969" depart="1744.20" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_970" depart="1746.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_971" depart="1747.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_972" depart="1749.60" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_973" depart="1751.40" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_974" depart="1753.20" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C5"/>
    </vehicle>
    <vehicle id="spider_975" depart="1755.00" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_976" depart="1756.80" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_977" depart="1758.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_978" depart="1760.40" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_979" depart="1762.20" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_980" depart="1764.00" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_981" depart="1765.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_982" depart="1767.60" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C5 C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_983" depart="1769.40" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_984" depart="1771.20" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_985" depart="1773.00" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_986" depart="1774.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3"/>
    </vehicle>
    <vehicle id="spider_987" depart="1776.60" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_988" depart="1778.40" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5A1 B5A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_989" depart="1780.20" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_990" depart="1782.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_991" depart="1783.80" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_992" depart="1785.60" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1C5 C1C5.292.67 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_993" depart="1787.40" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_994" depart="1789.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_995" depart="1791.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_996" depart="1792.80" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_997" depart="1794.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_998" depart="1796.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_999" depart="1798.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_1000" depart="1800.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1001" depart="1801.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1002" depart="1803.60" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_1003" depart="1805.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_1004" depart="1807.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1005" depart="1809.00" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1006" depart="1810.80" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1007" depart="1812.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1008" depart="1814.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1009" depart="1816.20" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1010" depart="1818.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1011" depart="1819.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1012" depart="1821.60" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1013" depart="1823.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_1014" depart="1825.20" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1015" depart="1827.00" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1016" depart="1828.80" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1017" depart="1830.60" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1018" depart="1832.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1019" depart="1834.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1020" depart="1836.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1021" depart="1837.80" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1022" depart="1839.60" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_1023" depart="1841.40" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1024" depart="1843.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1025" depart="1845.00" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1026" depart="1846.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_1027" depart="1848.60" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1028" depart="1850.40" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1029" depart="1852.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_1030" depart="1854.00" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1"/>
    </vehicle>
    <vehicle id="spider_1031" depart="1855.80" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1032" depart="1857.60" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_1033" depart="1859.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1034" depart="1861.20" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_1035" depart="1863.00" departLane="best" departSpeed="max">
        <route edges="D5C5.90.00 C5B5 C5B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_1036" depart="1864.80" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1037" depart="1866.60" departLane="best" departSpeed="max">
        <route edges="B2B3.116.34 B3B4 B3B4.116.34 B4B5 B4B5.116.34 B5A1"/>
    </vehicle>
    <vehicle id="spider_1038" depart="1868.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1039" depart="1870.20" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_1040" depart="1872.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1041" depart="1873.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1042" depart="1875.60" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1043" depart="1877.40" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_1044" depart="1879.20" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_1045" depart="1881.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1046" depart="1882.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1047" depart="1884.60" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1048" depart="1886.40" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1049" depart="1888.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1050" depart="1890.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1051" depart="1891.80" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_1052" depart="1893.60" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1053" depart="1895.40" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1054" depart="1897.20" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1055" depart="1899.00" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1056" depart="1900.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_1057" depart="1902.60" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1058" depart="1904.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1059" depart="1906.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1060" depart="1908.00" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1061" depart="1909.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1062" depart="1911.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1063" depart="1913.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1064" depart="1915.20" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1065" depart="1917.00" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1066" depart="1918.80" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_1067" depart="1920.60" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1068" depart="1922.40" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1069" depart="1924.20" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1070" depart="1926.00" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1071" depart="1927.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1072" depart="1929.60" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1073" depart="1931.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4"/>
    </vehicle>
    <vehicle id="spider_1074" depart="1933.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1075" depart="1935.00" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1076" depart="1936.80" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_1077" depart="1938.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1078" depart="1940.40" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_1079" depart="1942.20" departLane="best" departSpeed="max">
        <route edges="C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1080" depart="1944.00" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1081" depart="1945.80" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1082" depart="1947.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1083" depart="1949.40" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1084" depart="1951.20" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1C2"/>
    </vehicle>
    <vehicle id="spider_1085" depart="1953.00" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1086" depart="1954.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C5 C1C5.292.67 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1087" depart="1956.60" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1088" depart="1958.40" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5"/>
    </vehicle>
    <vehicle id="spider_1089" depart="1960.20" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1090" depart="1962.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4"/>
    </vehicle>
    <vehicle id="spider_1091" depart="1963.80" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1092" depart="1965.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_1093" depart="1967.40" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_1094" depart="1969.20" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1095" depart="1971.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1096" depart="1972.80" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1097" depart="1974.60" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1098" depart="1976.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1099" depart="1978.20" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_1100" depart="1980.00" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_1101" depart="1981.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1102" depart="1983.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1103" depart="1985.40" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1104" depart="1987.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_1105" depart="1989.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_1106" depart="1990.80" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1107" depart="1992.60" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1108" depart="1994.40" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1109" depart="1996.20" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1110" depart="1998.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1111" depart="1999.80" departLane="best" departSpeed="max">
        <route edges="B2B3.116.34 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_1112" depart="2001.60" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1113" depart="2003.40" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1114" depart="2005.20" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1115" depart="2007.00" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1116" depart="2008.80" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_1117" depart="2010.60" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1118" depart="2012.40" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C5"/>
    </vehicle>
    <vehicle id="spider_1119" depart="2014.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1120" depart="2016.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5C1"/>
    </vehicle>
    <vehicle id="spider_1121" depart="2017.80" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1122" depart="2019.60" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1123" depart="2021.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1124" depart="2023.20" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1125" depart="2025.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1126" depart="2026.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1127" depart="2028.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_1128" depart="2030.40" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1129" depart="2032.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1130" depart="2034.00" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1131" depart="2035.80" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_1132" depart="2037.60" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1133" depart="2039.40" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1134" depart="2041.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_1135" depart="2043.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1136" depart="2044.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_1137" depart="2046.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1138" depart="2048.40" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_1139" depart="2050.20" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1140" depart="2052.00" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1141" depart="2053.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1142" depart="2055.60" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1143" depart="2057.40" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1144" depart="2059.20" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1145" depart="2061.00" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1146" depart="2062.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1147" depart="2064.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1148" depart="2066.40" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1149" depart="2068.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1150" depart="2070.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1151" depart="2071.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1152" depart="2073.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1153" depart="2075.40" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1154" depart="2077.20" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1155" depart="2079.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_1156" depart="2080.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1157" depart="2082.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1158" depart="2084.40" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1159" depart="2086.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_1160" depart="2088.00" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1161" depart="2089.80" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5C5"/>
    </vehicle>
    <vehicle id="spider_1162" depart="2091.60" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1163" depart="2093.40" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_1164" depart="2095.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1165" depart="2097.00" departLane="best" departSpeed="max">
        <route edges="B3C3"/>
    </vehicle>
    <vehicle id="spider_1166" depart="2098.80" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1167" depart="2100.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1168" depart="2102.40" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1169" depart="2104.20" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1170" depart="2106.00" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1171" depart="2107.80" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_1172" depart="2109.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1173" depart="2111.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1174" depart="2113.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1175" depart="2115.00" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1176" depart="2116.80" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1177" depart="2118.60" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1178" depart="2120.40" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1179" depart="2122.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1180" depart="2124.00" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1181" depart="2125.80" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2B3"/>
    </vehicle>
    <vehicle id="spider_1182" depart="2127.60" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1183" depart="2129.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1184" depart="2131.20" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1185" depart="2133.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1186" depart="2134.80" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1187" depart="2136.60" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1188" depart="2138.40" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1189" depart="2140.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1190" depart="2142.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1191" depart="2143.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1192" depart="2145.60" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1"/>
    </vehicle>
    <vehicle id="spider_1193" depart="2147.40" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1194" depart="2149.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_1195" depart="2151.00" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C3 C2C3.292.67 C3C4"/>
    </vehicle>
    <vehicle id="spider_1196" depart="2152.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1197" depart="2154.60" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1198" depart="2156.40" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_1199" depart="2158.20" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_1200" depart="2160.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1201" depart="2161.80" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1202" depart="2163.60" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1203" depart="2165.40" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1204" depart="2167.20" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_1205" depart="2169.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1206" depart="2170.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1207" depart="2172.60" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1208" depart="2174.40" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_1209" depart="2176.20" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1A1"/>
    </vehicle>
    <vehicle id="spider_1210" depart="2178.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3"/>
    </vehicle>
    <vehicle id="spider_1211" depart="2179.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1212" depart="2181.60" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1213" depart="2183.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_1214" depart="2185.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1215" depart="2187.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1216" depart="2188.80" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1217" depart="2190.60" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1218" depart="2192.40" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1219" depart="2194.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1220" depart="2196.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B3"/>
    </vehicle>
    <vehicle id="spider_1221" depart="2197.80" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1222" depart="2199.60" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4"/>
    </vehicle>
    <vehicle id="spider_1223" depart="2201.40" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1224" depart="2203.20" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1225" depart="2205.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1226" depart="2206.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4C3 C4C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1227" depart="2208.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1228" depart="2210.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_1229" depart="2212.20" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1230" depart="2214.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1231" depart="2215.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_1232" depart="2217.60" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1233" depart="2219.40" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1234" depart="2221.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1235" depart="2223.00" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1236" depart="2224.80" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1237" depart="2226.60" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1238" depart="2228.40" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1239" depart="2230.20" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2"/>
    </vehicle>
    <vehicle id="spider_1240" depart="2232.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1241" depart="2233.80" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_1242" depart="2235.60" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1243" depart="2237.40" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1244" depart="2239.20" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1245" depart="2241.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1246" depart="2242.80" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1247" depart="2244.60" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1A1"/>
    </vehicle>
    <vehicle id="spider_1248" depart="2246.40" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1249" depart="2248.20" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_1250" depart="2250.00" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1251" depart="2251.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1252" depart="2253.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1253" depart="2255.40" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1254" depart="2257.20" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1255" depart="2259.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1256" depart="2260.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_1257" depart="2262.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1258" depart="2264.40" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1B1"/>
    </vehicle>
    <vehicle id="spider_1259" depart="2266.20" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1260" depart="2268.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_1261" depart="2269.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1262" depart="2271.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1263" depart="2273.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1264" depart="2275.20" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4C5 C4C5.292.67 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1265" depart="2277.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_1266" depart="2278.80" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1267" depart="2280.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1268" depart="2282.40" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1"/>
    </vehicle>
    <vehicle id="spider_1269" depart="2284.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1270" depart="2286.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1271" depart="2287.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1272" depart="2289.60" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1273" depart="2291.40" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1274" depart="2293.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_1275" depart="2295.00" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1276" depart="2296.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1277" depart="2298.60" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_1278" depart="2300.40" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1279" depart="2302.20" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1280" depart="2304.00" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1281" depart="2305.80" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1B2 B1B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1282" depart="2307.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1283" depart="2309.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1284" depart="2311.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1285" depart="2313.00" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_1286" depart="2314.80" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4C5 C4C5.292.67 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1287" depart="2316.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1288" depart="2318.40" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1289" depart="2320.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_1290" depart="2322.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1291" depart="2323.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1292" depart="2325.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_1293" depart="2327.40" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_1294" depart="2329.20" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1295" depart="2331.00" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1296" depart="2332.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5"/>
    </vehicle>
    <vehicle id="spider_1297" depart="2334.60" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1298" depart="2336.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1299" depart="2338.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1300" depart="2340.00" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1A1 B1A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_1301" depart="2341.80" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1302" depart="2343.60" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_1303" depart="2345.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1304" depart="2347.20" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1305" depart="2349.00" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1306" depart="2350.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1307" depart="2352.60" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1308" depart="2354.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1309" depart="2356.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1310" depart="2358.00" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5"/>
    </vehicle>
    <vehicle id="spider_1311" depart="2359.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1312" depart="2361.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1313" depart="2363.40" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1314" depart="2365.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_1315" depart="2367.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1316" depart="2368.80" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C5"/>
    </vehicle>
    <vehicle id="spider_1317" depart="2370.60" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1318" depart="2372.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1319" depart="2374.20" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1320" depart="2376.00" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_1321" depart="2377.80" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1322" depart="2379.60" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1323" depart="2381.40" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_1324" depart="2383.20" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1325" depart="2385.00" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1326" depart="2386.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1327" depart="2388.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1328" depart="2390.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1329" depart="2392.20" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2"/>
    </vehicle>
    <vehicle id="spider_1330" depart="2394.00" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1331" depart="2395.80" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1332" depart="2397.60" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1333" depart="2399.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1334" depart="2401.20" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1335" depart="2403.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_1336" depart="2404.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1337" depart="2406.60" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1338" depart="2408.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_1339" depart="2410.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_1340" depart="2412.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1"/>
    </vehicle>
    <vehicle id="spider_1341" depart="2413.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_1342" depart="2415.60" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_1343" depart="2417.40" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1344" depart="2419.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_1345" depart="2421.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_1346" depart="2422.80" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1347" depart="2424.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5"/>
    </vehicle>
    <vehicle id="spider_1348" depart="2426.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1349" depart="2428.20" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1350" depart="2430.00" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_1351" depart="2431.80" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_1352" depart="2433.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_1353" depart="2435.40" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1354" depart="2437.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1355" depart="2439.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1356" depart="2440.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1357" depart="2442.60" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1B2"/>
    </vehicle>
    <vehicle id="spider_1358" depart="2444.40" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1359" depart="2446.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1360" depart="2448.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1361" depart="2449.80" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1362" depart="2451.60" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1363" depart="2453.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_1364" depart="2455.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_1365" depart="2457.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1366" depart="2458.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1367" depart="2460.60" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1368" depart="2462.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1369" depart="2464.20" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1370" depart="2466.00" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1371" depart="2467.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5"/>
    </vehicle>
    <vehicle id="spider_1372" depart="2469.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_1373" depart="2471.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1374" depart="2473.20" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_1375" depart="2475.00" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1376" depart="2476.80" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2"/>
    </vehicle>
    <vehicle id="spider_1377" depart="2478.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1378" depart="2480.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1379" depart="2482.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1380" depart="2484.00" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1381" depart="2485.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_1382" depart="2487.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1383" depart="2489.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4"/>
    </vehicle>
    <vehicle id="spider_1384" depart="2491.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1385" depart="2493.00" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1386" depart="2494.80" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1387" depart="2496.60" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1388" depart="2498.40" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_1389" depart="2500.20" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1390" depart="2502.00" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1391" depart="2503.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_1392" depart="2505.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_1393" depart="2507.40" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1394" depart="2509.20" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B3 B2B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1395" depart="2511.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_1396" depart="2512.80" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1397" depart="2514.60" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_1398" depart="2516.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_1399" depart="2518.20" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1400" depart="2520.00" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5B1"/>
    </vehicle>
    <vehicle id="spider_1401" depart="2521.80" departLane="best" departSpeed="max">
        <route edges="C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1402" depart="2523.60" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1403" depart="2525.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1404" depart="2527.20" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1405" depart="2529.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1406" depart="2530.80" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1407" depart="2532.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2"/>
    </vehicle>
    <vehicle id="spider_1408" depart="2534.40" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1409" depart="2536.20" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1410" depart="2538.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1411" depart="2539.80" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2B3"/>
    </vehicle>
    <vehicle id="spider_1412" depart="2541.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1413" depart="2543.40" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1414" depart="2545.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1415" depart="2547.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1416" depart="2548.80" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1417" depart="2550.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1418" depart="2552.40" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3 A1B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1419" depart="2554.20" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_1420" depart="2556.00" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_1421" depart="2557.80" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1422" depart="2559.60" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1423" depart="2561.40" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1424" depart="2563.20" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1425" depart="2565.00" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1426" depart="2566.80" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_1427" depart="2568.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1428" depart="2570.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4"/>
    </vehicle>
    <vehicle id="spider_1429" depart="2572.20" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B2 A1B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1430" depart="2574.00" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1431" depart="2575.80" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_1432" depart="2577.60" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1433" depart="2579.40" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1434" depart="2581.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1435" depart="2583.00" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1436" depart="2584.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1437" depart="2586.60" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5A1"/>
    </vehicle>
    <vehicle id="spider_1438" depart="2588.40" departLane="best" departSpeed="max">
        <route edges="C1C2"/>
    </vehicle>
    <vehicle id="spider_1439" depart="2590.20" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1440" depart="2592.00" departLane="best" departSpeed="max">
        <route edges="D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_1441" depart="2593.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1442" depart="2595.60" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_1443" depart="2597.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_1444" depart="2599.20" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1445" depart="2601.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1446" depart="2602.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_1447" depart="2604.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1448" depart="2606.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1449" depart="2608.20" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_1450" depart="2610.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_1451" depart="2611.80" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3C2"/>
    </vehicle>
    <vehicle id="spider_1452" depart="2613.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1453" depart="2615.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1454" depart="2617.20" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_1455" depart="2619.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1456" depart="2620.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1457" depart="2622.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_1458" depart="2624.40" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1459" depart="2626.20" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1460" depart="2628.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1461" depart="2629.80" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1462" depart="2631.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1463" depart="2633.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1464" depart="2635.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_1465" depart="2637.00" departLane="best" departSpeed="max">
        <route edges="B2B3.116.34 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1466" depart="2638.80" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_1467" depart="2640.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1468" depart="2642.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1469" depart="2644.20" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1470" depart="2646.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_1471" depart="2647.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1472" depart="2649.60" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5"/>
    </vehicle>
    <vehicle id="spider_1473" depart="2651.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_1474" depart="2653.20" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1475" depart="2655.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1476" depart="2656.80" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1477" depart="2658.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1"/>
    </vehicle>
    <vehicle id="spider_1478" depart="2660.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1479" depart="2662.20" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_1480" depart="2664.00" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1481" depart="2665.80" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1A1 B1A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_1482" depart="2667.60" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1483" depart="2669.40" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_1484" depart="2671.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1485" depart="2673.00" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_1486" depart="2674.80" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1487" depart="2676.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1488" depart="2678.40" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1489" depart="2680.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1490" depart="2682.00" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1491" depart="2683.80" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1492" depart="2685.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1493" depart="2687.40" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1494" depart="2689.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1495" depart="2691.00" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1496" depart="2692.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1497" depart="2694.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1498" depart="2696.40" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1499" depart="2698.20" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1A1 B1A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1500" depart="2700.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2C1 C2C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1501" depart="2701.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1502" depart="2703.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_1503" depart="2705.40" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1504" depart="2707.20" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1505" depart="2709.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1506" depart="2710.80" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1507" depart="2712.60" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_1508" depart="2714.40" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1509" depart="2716.20" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1C5 C1C5.292.67 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1510" depart="2718.00" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1511" depart="2719.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1512" depart="2721.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1513" depart="2723.40" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1514" depart="2725.20" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1515" depart="2727.00" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1516" depart="2728.80" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1517" depart="2730.60" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1518" depart="2732.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1519" depart="2734.20" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1520" depart="2736.00" departLane="best" departSpeed="max">
        <route edges="C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1521" depart="2737.80" departLane="best" departSpeed="max">
        <route edges="D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1522" depart="2739.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1523" depart="2741.40" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1524" depart="2743.20" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1525" depart="2745.00" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B4 B3B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_1526" depart="2746.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1527" depart="2748.60" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1528" depart="2750.40" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1529" depart="2752.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1530" depart="2754.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1"/>
    </vehicle>
    <vehicle id="spider_1531" depart="2755.80" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1532" depart="2757.60" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1B1"/>
    </vehicle>
    <vehicle id="spider_1533" depart="2759.40" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_1534" depart="2761.20" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1535" depart="2763.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1536" depart="2764.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1537" depart="2766.60" departLane="best" departSpeed="max">
        <route edges="A1B4 A1B4.90.00 B4B5 B4B5.116.34 B5A1"/>
    </vehicle>
    <vehicle id="spider_1538" depart="2768.40" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1539" depart="2770.20" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1540" depart="2772.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1541" depart="2773.80" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1542" depart="2775.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1543" depart="2777.40" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1544" depart="2779.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4"/>
    </vehicle>
    <vehicle id="spider_1545" depart="2781.00" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1546" depart="2782.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_1547" depart="2784.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1548" depart="2786.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_1549" depart="2788.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1550" depart="2790.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1551" depart="2791.80" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1552" depart="2793.60" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_1553" depart="2795.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1554" depart="2797.20" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1555" depart="2799.00" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1556" depart="2800.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1557" depart="2802.60" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1558" depart="2804.40" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1559" depart="2806.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_1560" depart="2808.00" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1561" depart="2809.80" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1562" depart="2811.60" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1563" depart="2813.40" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1564" depart="2815.20" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_1565" depart="2817.00" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1566" depart="2818.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_1567" depart="2820.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00"/>
    </vehicle>
    <vehicle id="spider_1568" depart="2822.40" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1569" depart="2824.20" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_1570" depart="2826.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1571" depart="2827.80" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1572" depart="2829.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1573" depart="2831.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1574" depart="2833.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_1575" depart="2835.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1576" depart="2836.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1577" depart="2838.60" departLane="best" departSpeed="max">
        <route edges="B4B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5B4"/>
    </vehicle>
    <vehicle id="spider_1578" depart="2840.40" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1579" depart="2842.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1B2"/>
    </vehicle>
    <vehicle id="spider_1580" depart="2844.00" departLane="best" departSpeed="max">
        <route edges="C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_1581" depart="2845.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1582" depart="2847.60" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_1583" depart="2849.40" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1584" depart="2851.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_1585" depart="2853.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1586" depart="2854.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_1587" depart="2856.60" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1588" depart="2858.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_1589" depart="2860.20" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1590" depart="2862.00" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_1591" depart="2863.80" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1592" depart="2865.60" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1593" depart="2867.40" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B1 B5B1.116.34 B1B2"/>
    </vehicle>
    <vehicle id="spider_1594" depart="2869.20" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1595" depart="2871.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1596" depart="2872.80" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1597" depart="2874.60" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1598" depart="2876.40" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1599" depart="2878.20" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1"/>
    </vehicle>
    <vehicle id="spider_1600" depart="2880.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2B3"/>
    </vehicle>
    <vehicle id="spider_1601" depart="2881.80" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1602" depart="2883.60" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1603" depart="2885.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1604" depart="2887.20" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1605" depart="2889.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1606" depart="2890.80" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1607" depart="2892.60" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1608" depart="2894.40" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3A1 B3A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1609" depart="2896.20" departLane="best" departSpeed="max">
        <route edges="C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1610" depart="2898.00" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5"/>
    </vehicle>
    <vehicle id="spider_1611" depart="2899.80" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_1612" depart="2901.60" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1613" depart="2903.40" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1614" depart="2905.20" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1615" depart="2907.00" departLane="best" departSpeed="max">
        <route edges="C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1616" depart="2908.80" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1617" depart="2910.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1618" depart="2912.40" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1619" depart="2914.20" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1620" depart="2916.00" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1621" depart="2917.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1622" depart="2919.60" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1623" depart="2921.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1624" depart="2923.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1625" depart="2925.00" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1626" depart="2926.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1627" depart="2928.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1628" depart="2930.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_1629" depart="2932.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1630" depart="2934.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1631" depart="2935.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1632" depart="2937.60" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1633" depart="2939.40" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1634" depart="2941.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_1635" depart="2943.00" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_1636" depart="2944.80" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1637" depart="2946.60" departLane="best" departSpeed="max">
        <route edges="D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1638" depart="2948.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1639" depart="2950.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1640" depart="2952.00" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1641" depart="2953.80" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_1642" depart="2955.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1643" depart="2957.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1644" depart="2959.20" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1645" depart="2961.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1646" depart="2962.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1"/>
    </vehicle>
    <vehicle id="spider_1647" depart="2964.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1648" depart="2966.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_1649" depart="2968.20" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1650" depart="2970.00" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1651" depart="2971.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1652" depart="2973.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_1653" depart="2975.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1654" depart="2977.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1655" depart="2979.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1656" depart="2980.80" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1657" depart="2982.60" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_1658" depart="2984.40" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1659" depart="2986.20" departLane="best" departSpeed="max">
        <route edges="C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1660" depart="2988.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1661" depart="2989.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1662" depart="2991.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1663" depart="2993.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1664" depart="2995.20" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1A1 B1A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1665" depart="2997.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1666" depart="2998.80" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1667" depart="3000.60" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1668" depart="3002.40" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_1669" depart="3004.20" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1B5"/>
    </vehicle>
    <vehicle id="spider_1670" depart="3006.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1671" depart="3007.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1672" depart="3009.60" departLane="best" departSpeed="max">
        <route edges="B5B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_1673" depart="3011.40" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_1674" depart="3013.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1675" depart="3015.00" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_1676" depart="3016.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1677" depart="3018.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1678" depart="3020.40" departLane="best" departSpeed="max">
        <route edges="B1C1 B1C1.90.00 C1C2 C1C2.292.67 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1679" depart="3022.20" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1680" depart="3024.00" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3"/>
    </vehicle>
    <vehicle id="spider_1681" depart="3025.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5"/>
    </vehicle>
    <vehicle id="spider_1682" depart="3027.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1683" depart="3029.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1684" depart="3031.20" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1685" depart="3033.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_1686" depart="3034.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1687" depart="3036.60" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1688" depart="3038.40" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_1689" depart="3040.20" departLane="best" departSpeed="max">
        <route edges="B2B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1690" depart="3042.00" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1691" depart="3043.80" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1692" depart="3045.60" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1693" depart="3047.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1694" depart="3049.20" departLane="best" departSpeed="max">
        <route edges="C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1695" depart="3051.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1696" depart="3052.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_1697" depart="3054.60" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1698" depart="3056.40" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1699" depart="3058.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1"/>
    </vehicle>
    <vehicle id="spider_1700" depart="3060.00" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1701" depart="3061.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C3 C4C3.292.67 C3C2 C3C2.292.67 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1702" depart="3063.60" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1703" depart="3065.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1704" depart="3067.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1705" depart="3069.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4"/>
    </vehicle>
    <vehicle id="spider_1706" depart="3070.80" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1707" depart="3072.60" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2A1"/>
    </vehicle>
    <vehicle id="spider_1708" depart="3074.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1709" depart="3076.20" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1710" depart="3078.00" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_1711" depart="3079.80" departLane="best" departSpeed="max">
        <route edges="C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_1712" depart="3081.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1713" depart="3083.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1714" depart="3085.20" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1715" depart="3087.00" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1716" depart="3088.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1717" depart="3090.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1718" depart="3092.40" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3B2 B3B2.116.34 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1719" depart="3094.20" departLane="best" departSpeed="max">
        <route edges="C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1720" depart="3096.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_1721" depart="3097.80" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1722" depart="3099.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1723" depart="3101.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1724" depart="3103.20" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1725" depart="3105.00" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1726" depart="3106.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1727" depart="3108.60" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1728" depart="3110.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_1729" depart="3112.20" departLane="best" departSpeed="max">
        <route edges="B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1730" depart="3114.00" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1731" depart="3115.80" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_1732" depart="3117.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4B3"/>
    </vehicle>
    <vehicle id="spider_1733" depart="3119.40" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1734" depart="3121.20" departLane="best" departSpeed="max">
        <route edges="C2C3 C2C3.292.67 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1735" depart="3123.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1736" depart="3124.80" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1"/>
    </vehicle>
    <vehicle id="spider_1737" depart="3126.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1738" depart="3128.40" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1739" depart="3130.20" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1740" depart="3132.00" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1741" depart="3133.80" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5"/>
    </vehicle>
    <vehicle id="spider_1742" depart="3135.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1743" depart="3137.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1744" depart="3139.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1745" depart="3141.00" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1746" depart="3142.80" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B3 A1B3.90.00 B3C3"/>
    </vehicle>
    <vehicle id="spider_1747" depart="3144.60" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1748" depart="3146.40" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1749" depart="3148.20" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1750" depart="3150.00" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1751" depart="3151.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00"/>
    </vehicle>
    <vehicle id="spider_1752" depart="3153.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1753" depart="3155.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2 C1C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1754" depart="3157.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4C3"/>
    </vehicle>
    <vehicle id="spider_1755" depart="3159.00" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_1756" depart="3160.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1757" depart="3162.60" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1758" depart="3164.40" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_1759" depart="3166.20" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1760" depart="3168.00" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1761" depart="3169.80" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1762" depart="3171.60" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4C5 C4C5.292.67 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1763" depart="3173.40" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1764" depart="3175.20" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1765" depart="3177.00" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5 C1C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_1766" depart="3178.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1767" depart="3180.60" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1768" depart="3182.40" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1769" depart="3184.20" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1770" depart="3186.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1771" depart="3187.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5C4"/>
    </vehicle>
    <vehicle id="spider_1772" depart="3189.60" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1773" depart="3191.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_1774" depart="3193.20" departLane="best" departSpeed="max">
        <route edges="B4B3.116.34 B3A1 B3A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1775" depart="3195.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1776" depart="3196.80" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3B2"/>
    </vehicle>
    <vehicle id="spider_1777" depart="3198.60" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1778" depart="3200.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1779" depart="3202.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5"/>
    </vehicle>
    <vehicle id="spider_1780" depart="3204.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1781" depart="3205.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1782" depart="3207.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_1783" depart="3209.40" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1784" depart="3211.20" departLane="best" departSpeed="max">
        <route edges="A1B4.90.00 B4B5 B4B5.116.34 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1785" depart="3213.00" departLane="best" departSpeed="max">
        <route edges="C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1786" depart="3214.80" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1787" depart="3216.60" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_1788" depart="3218.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00 B5B1 B5B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1789" depart="3220.20" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1790" depart="3222.00" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1791" depart="3223.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1792" depart="3225.60" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C2 C3C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1793" depart="3227.40" departLane="best" departSpeed="max">
        <route edges="A1B3 A1B3.90.00 B3B4 B3B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1794" depart="3229.20" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_1795" depart="3231.00" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2A1 B2A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1796" depart="3232.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1797" depart="3234.60" departLane="best" departSpeed="max">
        <route edges="C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5"/>
    </vehicle>
    <vehicle id="spider_1798" depart="3236.40" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1799" depart="3238.20" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5C1 C5C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1800" depart="3240.00" departLane="best" departSpeed="max">
        <route edges="D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1801" depart="3241.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B1"/>
    </vehicle>
    <vehicle id="spider_1802" depart="3243.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1803" depart="3245.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1"/>
    </vehicle>
    <vehicle id="spider_1804" depart="3247.20" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1805" depart="3249.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1806" depart="3250.80" departLane="best" departSpeed="max">
        <route edges="B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1807" depart="3252.60" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4B5"/>
    </vehicle>
    <vehicle id="spider_1808" depart="3254.40" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1809" depart="3256.20" departLane="best" departSpeed="max">
        <route edges="C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1810" depart="3258.00" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1811" depart="3259.80" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1812" depart="3261.60" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1813" depart="3263.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4C3"/>
    </vehicle>
    <vehicle id="spider_1814" depart="3265.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1815" depart="3267.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1816" depart="3268.80" departLane="best" departSpeed="max">
        <route edges="A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4B3 B4B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1817" depart="3270.60" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5C1"/>
    </vehicle>
    <vehicle id="spider_1818" depart="3272.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1819" depart="3274.20" departLane="best" departSpeed="max">
        <route edges="B4A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1820" depart="3276.00" departLane="best" departSpeed="max">
        <route edges="B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C2 C3C2.292.67"/>
    </vehicle>
    <vehicle id="spider_1821" depart="3277.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00"/>
    </vehicle>
    <vehicle id="spider_1822" depart="3279.60" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1823" depart="3281.40" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1824" depart="3283.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1825" depart="3285.00" departLane="best" departSpeed="max">
        <route edges="B1B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_1826" depart="3286.80" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1827" depart="3288.60" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1828" depart="3290.40" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1829" depart="3292.20" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1B5"/>
    </vehicle>
    <vehicle id="spider_1830" depart="3294.00" departLane="best" departSpeed="max">
        <route edges="C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C1"/>
    </vehicle>
    <vehicle id="spider_1831" depart="3295.80" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1"/>
    </vehicle>
    <vehicle id="spider_1832" depart="3297.60" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1833" depart="3299.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1834" depart="3301.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1835" depart="3303.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1836" depart="3304.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1837" depart="3306.60" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1838" depart="3308.40" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1839" depart="3310.20" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1840" depart="3312.00" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1841" depart="3313.80" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1842" depart="3315.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1843" depart="3317.40" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1844" depart="3319.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5C4 C5C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1845" depart="3321.00" departLane="best" departSpeed="max">
        <route edges="C3C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_1846" depart="3322.80" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3"/>
    </vehicle>
    <vehicle id="spider_1847" depart="3324.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5C1 C5C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1848" depart="3326.40" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1849" depart="3328.20" departLane="best" departSpeed="max">
        <route edges="B1C1.90.00 C1C2 C1C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34 B3A1"/>
    </vehicle>
    <vehicle id="spider_1850" depart="3330.00" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1851" depart="3331.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1852" depart="3333.60" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1853" depart="3335.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1854" depart="3337.20" departLane="best" departSpeed="max">
        <route edges="C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5"/>
    </vehicle>
    <vehicle id="spider_1855" depart="3339.00" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1856" depart="3340.80" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1857" depart="3342.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1858" depart="3344.40" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1859" depart="3346.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1860" depart="3348.00" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C2"/>
    </vehicle>
    <vehicle id="spider_1861" depart="3349.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1862" depart="3351.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3"/>
    </vehicle>
    <vehicle id="spider_1863" depart="3353.40" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1864" depart="3355.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C4 C5C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1865" depart="3357.00" departLane="best" departSpeed="max">
        <route edges="A1B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_1866" depart="3358.80" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C4 C3C4.292.67 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1867" depart="3360.60" departLane="best" departSpeed="max">
        <route edges="B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1868" depart="3362.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_1869" depart="3364.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1870" depart="3366.00" departLane="best" departSpeed="max">
        <route edges="B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2"/>
    </vehicle>
    <vehicle id="spider_1871" depart="3367.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_1872" depart="3369.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1873" depart="3371.40" departLane="best" departSpeed="max">
        <route edges="B2C2.90.00 C2C3 C2C3.292.67 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1874" depart="3373.20" departLane="best" departSpeed="max">
        <route edges="B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
    <vehicle id="spider_1875" depart="3375.00" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1876" depart="3376.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1877" depart="3378.60" departLane="best" departSpeed="max">
        <route edges="A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1C5 C1C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_1878" depart="3380.40" departLane="best" departSpeed="max">
        <route edges="C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1879" depart="3382.20" departLane="best" departSpeed="max">
        <route edges="C3C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00"/>
    </vehicle>
    <vehicle id="spider_1880" depart="3384.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1881" depart="3385.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B4 A1B4.90.00"/>
    </vehicle>
    <vehicle id="spider_1882" depart="3387.60" departLane="best" departSpeed="max">
        <route edges="C4C5.292.67 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B4 A1B4.90.00 B4B5 B4B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1883" depart="3389.40" departLane="best" departSpeed="max">
        <route edges="C1C2.292.67 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1884" depart="3391.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1885" depart="3393.00" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1886" depart="3394.80" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_1887" depart="3396.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2B3 B2B3.116.34 B3A1 B3A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1888" depart="3398.40" departLane="best" departSpeed="max">
        <route edges="C2B2.90.00 B2B1 B2B1.116.34 B1B5"/>
    </vehicle>
    <vehicle id="spider_1889" depart="3400.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1890" depart="3402.00" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1891" depart="3403.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_1892" depart="3405.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1893" depart="3407.40" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4"/>
    </vehicle>
    <vehicle id="spider_1894" depart="3409.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1895" depart="3411.00" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1"/>
    </vehicle>
    <vehicle id="spider_1896" depart="3412.80" departLane="best" departSpeed="max">
        <route edges="B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1897" depart="3414.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1898" depart="3416.40" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1899" depart="3418.20" departLane="best" departSpeed="max">
        <route edges="C1C5 C1C5.292.67 C5C4 C5C4.292.67 C4C3 C4C3.292.67 C3B3"/>
    </vehicle>
    <vehicle id="spider_1900" depart="3420.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1901" depart="3421.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1902" depart="3423.60" departLane="best" departSpeed="max">
        <route edges="D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1903" depart="3425.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1904" depart="3427.20" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5B5"/>
    </vehicle>
    <vehicle id="spider_1905" depart="3429.00" departLane="best" departSpeed="max">
        <route edges="C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5C4"/>
    </vehicle>
    <vehicle id="spider_1906" depart="3430.80" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1C5 C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1907" depart="3432.60" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1908" depart="3434.40" departLane="best" departSpeed="max">
        <route edges="B4A1 B4A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4C4"/>
    </vehicle>
    <vehicle id="spider_1909" depart="3436.20" departLane="best" departSpeed="max">
        <route edges="B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1910" depart="3438.00" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1911" depart="3439.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1912" depart="3441.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4C5"/>
    </vehicle>
    <vehicle id="spider_1913" depart="3443.40" departLane="best" departSpeed="max">
        <route edges="D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1914" depart="3445.20" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C2 C3C2.292.67 C2C1 C2C1.292.67 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1915" depart="3447.00" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B3 B2B3.116.34 B3B4 B3B4.116.34"/>
    </vehicle>
    <vehicle id="spider_1916" depart="3448.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1917" depart="3450.60" departLane="best" departSpeed="max">
        <route edges="B5B1 B5B1.116.34 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1918" depart="3452.40" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5 A1B5.90.00 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1919" depart="3454.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2C2 B2C2.90.00 C2C3 C2C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1920" depart="3456.00" departLane="best" departSpeed="max">
        <route edges="B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1921" depart="3457.80" departLane="best" departSpeed="max">
        <route edges="B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2"/>
    </vehicle>
    <vehicle id="spider_1922" depart="3459.60" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C1 C5C1.292.67 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1923" depart="3461.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1924" depart="3463.20" departLane="best" departSpeed="max">
        <route edges="C4C3.292.67 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4 C3C4.292.67"/>
    </vehicle>
    <vehicle id="spider_1925" depart="3465.00" departLane="best" departSpeed="max">
        <route edges="C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1926" depart="3466.80" departLane="best" departSpeed="max">
        <route edges="C1C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1927" depart="3468.60" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3B2"/>
    </vehicle>
    <vehicle id="spider_1928" depart="3470.40" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5D5"/>
    </vehicle>
    <vehicle id="spider_1929" depart="3472.20" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B5 B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1930" depart="3474.00" departLane="best" departSpeed="max">
        <route edges="B2B3.116.34 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1931" depart="3475.80" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C3 C2C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1932" depart="3477.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C3 C4C3.292.67"/>
    </vehicle>
    <vehicle id="spider_1933" depart="3479.40" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4A1"/>
    </vehicle>
    <vehicle id="spider_1934" depart="3481.20" departLane="best" departSpeed="max">
        <route edges="A1B2.90.00 B2B3 B2B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1935" depart="3483.00" departLane="best" departSpeed="max">
        <route edges="B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1936" depart="3484.80" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C4"/>
    </vehicle>
    <vehicle id="spider_1937" depart="3486.60" departLane="best" departSpeed="max">
        <route edges="C5C4.292.67 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1938" depart="3488.40" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1939" depart="3490.20" departLane="best" departSpeed="max">
        <route edges="B4C4.90.00 C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1940" depart="3492.00" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1941" depart="3493.80" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2A1 B2A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1942" depart="3495.60" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2"/>
    </vehicle>
    <vehicle id="spider_1943" depart="3497.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1944" depart="3499.20" departLane="best" departSpeed="max">
        <route edges="B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4C5 C4C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1945" depart="3501.00" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1946" depart="3502.80" departLane="best" departSpeed="max">
        <route edges="B4C4 B4C4.90.00 C4C5 C4C5.292.67 C5B5 C5B5.90.00 B5B1 B5B1.116.34 B1C1 B1C1.90.00 C1C5 C1C5.292.67"/>
    </vehicle>
    <vehicle id="spider_1947" depart="3504.60" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1948" depart="3506.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2C1 C2C1.292.67 C1B1 C1B1.90.00 B1B2"/>
    </vehicle>
    <vehicle id="spider_1949" depart="3508.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5B4"/>
    </vehicle>
    <vehicle id="spider_1950" depart="3510.00" departLane="best" departSpeed="max">
        <route edges="D3C3.90.00 C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3"/>
    </vehicle>
    <vehicle id="spider_1951" depart="3511.80" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_1952" depart="3513.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1953" depart="3515.40" departLane="best" departSpeed="max">
        <route edges="D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1954" depart="3517.20" departLane="best" departSpeed="max">
        <route edges="A1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00"/>
    </vehicle>
    <vehicle id="spider_1955" depart="3519.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B2 A1B2.90.00 B2B1 B2B1.116.34"/>
    </vehicle>
    <vehicle id="spider_1956" depart="3520.80" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1957" depart="3522.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2"/>
    </vehicle>
    <vehicle id="spider_1958" depart="3524.40" departLane="best" departSpeed="max">
        <route edges="B2A1.90.00 A1B1 A1B1.90.00 B1B2 B1B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1959" depart="3526.20" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1960" depart="3528.00" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1C2 C1C2.292.67 C2D2"/>
    </vehicle>
    <vehicle id="spider_1961" depart="3529.80" departLane="best" departSpeed="max">
        <route edges="B3B4 B3B4.116.34 B4A1 B4A1.90.00 A1B5"/>
    </vehicle>
    <vehicle id="spider_1962" depart="3531.60" departLane="best" departSpeed="max">
        <route edges="A1B2 A1B2.90.00 B2B1 B2B1.116.34 B1C1 B1C1.90.00 C1C5 C1C5.292.67 C5B5 C5B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1963" depart="3533.40" departLane="best" departSpeed="max">
        <route edges="B5C5.90.00 C5C4 C5C4.292.67 C4C3 C4C3.292.67 C3D3"/>
    </vehicle>
    <vehicle id="spider_1964" depart="3535.20" departLane="best" departSpeed="max">
        <route edges="B2A1 B2A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1965" depart="3537.00" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4B4 C4B4.90.00 B4B5 B4B5.116.34 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1966" depart="3538.80" departLane="best" departSpeed="max">
        <route edges="C4C3 C4C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1967" depart="3540.60" departLane="best" departSpeed="max">
        <route edges="B3C3.90.00 C3C4 C3C4.292.67 C4D4"/>
    </vehicle>
    <vehicle id="spider_1968" depart="3542.40" departLane="best" departSpeed="max">
        <route edges="B4B5 B4B5.116.34 B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1B1 C1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1969" depart="3544.20" departLane="best" departSpeed="max">
        <route edges="D3C3 D3C3.90.00 C3B3 C3B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_1970" depart="3546.00" departLane="best" departSpeed="max">
        <route edges="B3A1 B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3B2 B3B2.116.34"/>
    </vehicle>
    <vehicle id="spider_1971" depart="3547.80" departLane="best" departSpeed="max">
        <route edges="C1B1.90.00 B1B5 B1B5.116.34 B5C5 B5C5.90.00"/>
    </vehicle>
    <vehicle id="spider_1972" depart="3549.60" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B5 B1B5.116.34 B5A1 B5A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1973" depart="3551.40" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3A1 B3A1.90.00 A1B4"/>
    </vehicle>
    <vehicle id="spider_1974" depart="3553.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1A1 B1A1.90.00 A1B4 A1B4.90.00 B4C4 B4C4.90.00 C4D4"/>
    </vehicle>
    <vehicle id="spider_1975" depart="3555.00" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B2 A1B2.90.00"/>
    </vehicle>
    <vehicle id="spider_1976" depart="3556.80" departLane="best" departSpeed="max">
        <route edges="C2C1.292.67 C1B1 C1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1977" depart="3558.60" departLane="best" departSpeed="max">
        <route edges="C3B3 C3B3.90.00 B3B2 B3B2.116.34 B2A1 B2A1.90.00 A1B3 A1B3.90.00 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1978" depart="3560.40" departLane="best" departSpeed="max">
        <route edges="B1B2 B1B2.116.34 B2A1 B2A1.90.00 A1B1 A1B1.90.00 B1B5 B1B5.116.34"/>
    </vehicle>
    <vehicle id="spider_1979" depart="3562.20" departLane="best" departSpeed="max">
        <route edges="C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1980" depart="3564.00" departLane="best" departSpeed="max">
        <route edges="B3B4.116.34 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1 B1C1.90.00 C1D1"/>
    </vehicle>
    <vehicle id="spider_1981" depart="3565.80" departLane="best" departSpeed="max">
        <route edges="B1B5.116.34 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B5 A1B5.90.00"/>
    </vehicle>
    <vehicle id="spider_1982" depart="3567.60" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1983" depart="3569.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1984" depart="3571.20" departLane="best" departSpeed="max">
        <route edges="A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00 A1B3 A1B3.90.00 B3B4"/>
    </vehicle>
    <vehicle id="spider_1985" depart="3573.00" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1 B1A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2D2"/>
    </vehicle>
    <vehicle id="spider_1986" depart="3574.80" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4C5 C4C5.292.67 C5D5"/>
    </vehicle>
    <vehicle id="spider_1987" depart="3576.60" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1B5"/>
    </vehicle>
    <vehicle id="spider_1988" depart="3578.40" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5B5 C5B5.90.00 B5A1 B5A1.90.00 A1B2 A1B2.90.00 B2C2 B2C2.90.00 C2C3"/>
    </vehicle>
    <vehicle id="spider_1989" depart="3580.20" departLane="best" departSpeed="max">
        <route edges="B3C3 B3C3.90.00 C3C2 C3C2.292.67 C2B2 C2B2.90.00 B2B3 B2B3.116.34"/>
    </vehicle>
    <vehicle id="spider_1990" depart="3582.00" departLane="best" departSpeed="max">
        <route edges="D4C4 D4C4.90.00 C4B4 C4B4.90.00 B4B3 B4B3.116.34 B3B2"/>
    </vehicle>
    <vehicle id="spider_1991" depart="3583.80" departLane="best" departSpeed="max">
        <route edges="B1A1.90.00 A1B5 A1B5.90.00 B5B4 B5B4.116.34 B4A1 B4A1.90.00"/>
    </vehicle>
    <vehicle id="spider_1992" depart="3585.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1993" depart="3587.40" departLane="best" departSpeed="max">
        <route edges="D2C2 D2C2.90.00 C2B2 C2B2.90.00 B2B1 B2B1.116.34 B1A1"/>
    </vehicle>
    <vehicle id="spider_1994" depart="3589.20" departLane="best" departSpeed="max">
        <route edges="C2C3.292.67 C3B3 C3B3.90.00 B3B4 B3B4.116.34 B4B5 B4B5.116.34 B5A1"/>
    </vehicle>
    <vehicle id="spider_1995" depart="3591.00" departLane="best" departSpeed="max">
        <route edges="B3A1.90.00 A1B4 A1B4.90.00 B4B3 B4B3.116.34 B3C3 B3C3.90.00 C3D3"/>
    </vehicle>
    <vehicle id="spider_1996" depart="3592.80" departLane="best" departSpeed="max">
        <route edges="B5C5 B5C5.90.00 C5C4 C5C4.292.67 C4B4 C4B4.90.00 B4A1 B4A1.90.00 A1B1 A1B1.90.00 B1C1"/>
    </vehicle>
    <vehicle id="spider_1997" depart="3594.60" departLane="best" departSpeed="max">
        <route edges="D5C5 D5C5.90.00 C5C1 C5C1.292.67 C1D1"/>
    </vehicle>
    <vehicle id="spider_1998" depart="3596.40" departLane="best" departSpeed="max">
        <route edges="B2C2 B2C2.90.00 C2C3 C2C3.292.67 C3B3 C3B3.90.00 B3A1 B3A1.90.00 A1B1 A1B1.90.00"/>
    </vehicle>
    <vehicle id="spider_1999" depart="3598.20" departLane="best" departSpeed="max">
        <route edges="D1C1 D1C1.90.00 C1B1 C1B1.90.00 B1B2 B1B2.116.34 B2C2 B2C2.90.00 C2C1 C2C1.292.67"/>
    </vehicle>
</routes>
