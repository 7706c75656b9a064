<?xml version="1.0"?>
<Project xmlns="http://schemas.microsoft.com/project">
  <Tasks>
    <Task><UID>1</UID><Duration>PT1H0M0S</Duration></Task>
    <Task><UID>2</UID><Duration>PT2H0M0S</Duration>
      <PredecessorLink><PredecessorUID>1</PredecessorUID><Type>3</Type></PredecessorLink>
    </Task>
  </Tasks>
</Project>
