"""The vehicle: its parameters (Table 2), the equations of motion (Eq. (1)-(3)) and their integration."""
