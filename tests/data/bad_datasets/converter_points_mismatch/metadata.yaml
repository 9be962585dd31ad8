# Bad dataset for tests/test_dataset.cpp: written by hand as a converter of real data might write it
# (CRLF line ends, other stream names, spaces, '+' signs, no ground truth). scans.csv line 3 says 2 points, points.csv has 1.
format_version: 1
source: hand-written converter output
scenario: corridor
seed: 0
robot_urdf: spot.urdf
rates: {radar: 20, imu: 100, joints: 180, contacts: 180}
frames: {body: trunk, imu: imu, radar: radar}
extrinsics:
  T_BI: {translation: [0, 0, 0], rotation: [0, 0, 0, 1]}
  T_BR: {translation: [0.56, 0, 0.05], rotation: [0, 0, 0, 1]}
sensors: {}
faults: []
streams: {radar: points.csv, radar_scans: scans.csv, imu: imu.csv, joints: joints.csv, contacts: contacts.csv}
