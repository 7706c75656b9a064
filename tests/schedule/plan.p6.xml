<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by hand after the P6 XML schema: durations and lags in hours,
     two calendars (8 and 10 working hours a day), a finish milestone. -->
<APIBusinessObjects xmlns="http://xmlns.oracle.com/Primavera/P6/V8.3/API/BusinessObjects">
  <Calendar><ObjectId>100</ObjectId><Name>Standard 8h</Name><HoursPerDay>8</HoursPerDay></Calendar>
  <Calendar><ObjectId>101</ObjectId><Name>Long days</Name><HoursPerDay>10</HoursPerDay></Calendar>
  <Project>
    <ObjectId>7</ObjectId><Id>HR-1</Id><Name>Haul road works</Name>
    <ActivityDefaultCalendarObjectId>100</ActivityDefaultCalendarObjectId>
    <Activity><ObjectId>2001</ObjectId><Id>A1000</Id><Name>Survey</Name><Type>Task Dependent</Type>
      <PlannedDuration>4</PlannedDuration></Activity>
    <Activity><ObjectId>2002</ObjectId><Id>A1010</Id><Name>Clearing</Name><Type>Task Dependent</Type>
      <PlannedDuration>1.5</PlannedDuration><CalendarObjectId>100</CalendarObjectId></Activity>
    <Activity><ObjectId>2003</ObjectId><Id>A1020</Id><Name>Excavation</Name><Type>Resource Dependent</Type>
      <PlannedDuration>8</PlannedDuration></Activity>
    <Activity><ObjectId>2004</ObjectId><Id>A1030</Id><Name>Foundations</Name><Type>Task Dependent</Type>
      <PlannedDuration>16</PlannedDuration><CalendarObjectId>101</CalendarObjectId></Activity>
    <Activity><ObjectId>2005</ObjectId><Id>A1040</Id><Name>Handover</Name><Type>Finish Milestone</Type>
      <PlannedDuration>0</PlannedDuration></Activity>
    <Relationship><ObjectId>1</ObjectId><PredecessorActivityObjectId>2001</PredecessorActivityObjectId>
      <SuccessorActivityObjectId>2003</SuccessorActivityObjectId><Type>Finish to Start</Type><Lag>0.5</Lag></Relationship>
    <Relationship><ObjectId>2</ObjectId><PredecessorActivityObjectId>2002</PredecessorActivityObjectId>
      <SuccessorActivityObjectId>2003</SuccessorActivityObjectId><Type>Finish to Start</Type><Lag>0.5</Lag></Relationship>
    <Relationship><ObjectId>3</ObjectId><PredecessorActivityObjectId>2003</PredecessorActivityObjectId>
      <SuccessorActivityObjectId>2004</SuccessorActivityObjectId><Type>Finish to Start</Type><Lag>0</Lag></Relationship>
    <Relationship><ObjectId>4</ObjectId><PredecessorActivityObjectId>2004</PredecessorActivityObjectId>
      <SuccessorActivityObjectId>2005</SuccessorActivityObjectId><Type>Finish to Start</Type><Lag>1</Lag></Relationship>
    <Relationship><ObjectId>5</ObjectId><PredecessorActivityObjectId>2002</PredecessorActivityObjectId>
      <SuccessorActivityObjectId>2005</SuccessorActivityObjectId><Type>Finish to Start</Type></Relationship>
  </Project>
</APIBusinessObjects>
