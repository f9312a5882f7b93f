<?xml version='1.0' encoding='utf-8'?>
<additional>
    <tlLogic id="A1" type="actuated" programID="actuated" offset="0">
        <phase duration="19" state="rrrrrgggGGgrrrrrrGGGgggrrrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrgggyygrrrrrryyygggrrrrrr" />
        <phase duration="6" state="rrrrrgggrrGrrrrrrrrrGGgrrrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrryyyrryrrrrrrrrryyyrrrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrr" />
        <phase duration="19" state="ggGGgrrrrrrGGGgggrrrrrrrrrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="ggyygrrrrrryyygggrrrrrrrrrrrr" />
        <phase duration="6" state="ggrrGrrrrrrrrrGGgrrrrrrrrrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyrryrrrrrrrrryyyrrrrrrrrrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrr" />
        <phase duration="19" state="GrrrrrrrrrrrrrrrrrrrrrrGGGGGG" minDur="5" maxDur="50" />
        <phase duration="3" state="yrrrrrrrrrrrrrrrrrrrrrryyyyyy" />
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="B1" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyygrrrryyygrrrr" />
        <phase duration="6" state="rrrGrrrrrrrGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrryrrrrrrryrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="rrrrGGGgrrrrGGgg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryygg" />
        <phase duration="6" state="rrrrrrrGrrrrrrGG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrryy" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="B2" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyygrrrryyygrrrr" />
        <phase duration="6" state="rrrGrrrrrrrGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrryrrrrrrryrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="rrrrGGGgrrrrGGgg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryygg" />
        <phase duration="6" state="rrrrrrrGrrrrrrGG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrryy" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="B3" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryyyg" />
        <phase duration="6" state="rrrrrrrGrrrrrrrG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrrry" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="GGGgrrrrGGggrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyygrrrryyggrrrr" />
        <phase duration="6" state="rrrGrrrrrrGGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrryrrrrrryyrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="B4" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryyyg" />
        <phase duration="6" state="rrrrrrrGrrrrrrrG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrrry" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="GGGgrrrrGGggrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyygrrrryyggrrrr" />
        <phase duration="6" state="rrrGrrrrrrGGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrryrrrrrryyrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="B5" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryyyg" />
        <phase duration="6" state="rrrrrrrGrrrrrrrG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrrry" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="GGggrrrrGGGgrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyggrrrryyygrrrr" />
        <phase duration="6" state="rrGGrrrrrrrGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rryyrrrrrrryrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="C1" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyygrrrryyygrrrr" />
        <phase duration="6" state="rrrGrrrrrrrGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrryrrrrrrryrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="rrrrGGGgrrrrGGgg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryygg" />
        <phase duration="6" state="rrrrrrrGrrrrrrGG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrryy" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="C2" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="GGGgrrrrGGGgrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyygrrrryyygrrrr" />
        <phase duration="6" state="rrrGrrrrrrrGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrryrrrrrrryrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="rrrrGGGgrrrrGGgg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryygg" />
        <phase duration="6" state="rrrrrrrGrrrrrrGG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrryy" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="C3" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryyyg" />
        <phase duration="6" state="rrrrrrrGrrrrrrrG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrrry" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="GGGgrrrrGGggrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyygrrrryyggrrrr" />
        <phase duration="6" state="rrrGrrrrrrGGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrryrrrrrryyrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="C4" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryyyg" />
        <phase duration="6" state="rrrrrrrGrrrrrrrG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrrry" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="GGGgrrrrGGggrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyygrrrryyggrrrr" />
        <phase duration="6" state="rrrGrrrrrrGGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rrryrrrrrryyrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    <tlLogic id="C5" type="actuated" programID="actuated" offset="0">
        <phase duration="31" state="rrrrGGGgrrrrGGGg" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrryyygrrrryyyg" />
        <phase duration="6" state="rrrrrrrGrrrrrrrG" minDur="5" maxDur="50" />
        <phase duration="3" state="rrrrrrryrrrrrrry" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
        <phase duration="31" state="GGggrrrrGGGgrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="yyggrrrryyygrrrr" />
        <phase duration="6" state="rrGGrrrrrrrGrrrr" minDur="5" maxDur="50" />
        <phase duration="3" state="rryyrrrrrrryrrrr" />
        <phase duration="2" state="rrrrrrrrrrrrrrrr" />
    </tlLogic>
    </additional>