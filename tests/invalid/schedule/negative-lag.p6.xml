<?xml version="1.0"?>
<APIBusinessObjects>
  <Project>
    <ObjectId>1</ObjectId>
    <Activity><ObjectId>11</ObjectId><Id>A1000</Id><PlannedDuration>8</PlannedDuration></Activity>
    <Activity><ObjectId>12</ObjectId><Id>A1010</Id><PlannedDuration>8</PlannedDuration></Activity>
    <Relationship><ObjectId>5</ObjectId><PredecessorActivityObjectId>11</PredecessorActivityObjectId>
      <SuccessorActivityObjectId>12</SuccessorActivityObjectId><Type>Finish to Start</Type><Lag>-2</Lag></Relationship>
  </Project>
</APIBusinessObjects>
