<?xml version="1.0"?>
<APIBusinessObjects>
  <Project>
    <ObjectId>1</ObjectId>
    <Activity><ObjectId>11</ObjectId><Id>A1000</Id><PlannedDuration>8</PlannedDuration></Activity>
    <Activity><ObjectId>12</ObjectId><Id>SUP</Id><Type>Level of Effort</Type></Activity>
  </Project>
</APIBusinessObjects>
