// Vector table of the MPS2 AN386 image (Cortex-M4F, CMSDK interrupt map).
#include <stdint.h>

extern "C" {
extern uint32_t __stack_top;
void Reset_Handler();
void DefaultHandler();
void NMI_Handler();
void SysTick_Handler();
void Timer0_Handler();
}

using Vector = void (*)();

__attribute__((section(".isr_vector"), used)) const Vector kVectorTable[16 + 32] = {
    reinterpret_cast<Vector>(&__stack_top),
    Reset_Handler,
    NMI_Handler,      // the CMSDK watchdog's interrupt
    DefaultHandler,   // HardFault
    DefaultHandler,   // MemManage
    DefaultHandler,   // BusFault
    DefaultHandler,   // UsageFault
    nullptr, nullptr, nullptr, nullptr,
    DefaultHandler,   // SVCall
    DefaultHandler,   // DebugMonitor
    nullptr,
    DefaultHandler,   // PendSV
    SysTick_Handler,
    // IRQ 0..31: UART0 RX/TX 0/1, ..., TIMER0 8, TIMER1 9, ...
    DefaultHandler, DefaultHandler, DefaultHandler, DefaultHandler,
    DefaultHandler, DefaultHandler, DefaultHandler, DefaultHandler,
    Timer0_Handler, DefaultHandler, DefaultHandler, DefaultHandler,
    DefaultHandler, DefaultHandler, DefaultHandler, DefaultHandler,
    DefaultHandler, DefaultHandler, DefaultHandler, DefaultHandler,
    DefaultHandler, DefaultHandler, DefaultHandler, DefaultHandler,
    DefaultHandler, DefaultHandler, DefaultHandler, DefaultHandler,
    DefaultHandler, DefaultHandler, DefaultHandler, DefaultHandler,
};
