# hardware: stand and sensor drivers (QtCore + QtSerialPort)
