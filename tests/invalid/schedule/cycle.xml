<?xml version="1.0"?>
<Project xmlns="http://schemas.microsoft.com/project">
  <Tasks>
    <Task><UID>1</UID><Duration>PT1H0M0S</Duration>
      <PredecessorLink><PredecessorUID>3</PredecessorUID></PredecessorLink></Task>
    <Task><UID>2</UID><Duration>PT1H0M0S</Duration>
      <PredecessorLink><PredecessorUID>1</PredecessorUID></PredecessorLink></Task>
    <Task><UID>3</UID><Duration>PT1H0M0S</Duration>
      <PredecessorLink><PredecessorUID>2</PredecessorUID></PredecessorLink></Task>
  </Tasks>
</Project>
